#include "engine/graph/plan_dot.h"

namespace fx::graph {
namespace {

// Pastel fills cycled by physical texture id, so aliased resources are easy to spot.
constexpr const char* kPalette[] = {"#cfe2f3", "#d9ead3", "#fff2cc", "#f4cccc", "#d9d2e9",
                                    "#fce5cd", "#d0e0e3", "#ead1dc", "#e6f0c2", "#c9daf8"};
constexpr int kPaletteSize = int(sizeof(kPalette) / sizeof(kPalette[0]));

// For text inside a quoted DOT string; labels join escaped pieces with "\\n" line breaks.
std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string passNode(const Plan& plan, size_t i) {
  const PlanPass& p = plan.passes[i];
  std::string label =
      std::to_string(i) + ": " + escape(p.name) + "\\n" + std::string(passKindName(p.kind));
  if (!p.effect.empty()) label += " (" + escape(p.effect) + ")";
  if (p.mode != PassMode::auto_) label += "\\n" + std::string(passModeName(p.mode));
  if (p.bounds)
    label += p.bounds->empty()
                 ? "\\nbounds empty"
                 : "\\nbounds " + std::to_string(p.bounds->width()) + "x" +
                       std::to_string(p.bounds->height()) + " at " + std::to_string(p.bounds->x0) +
                       "," + std::to_string(p.bounds->y0);
  if (!p.fused.empty()) label += "\\nfused " + std::to_string(p.fused.size()) + " passes";
  if (!p.fuseNote.empty()) label += "\\n" + escape(p.fuseNote);
  if (!p.tileNote.empty()) label += "\\n" + escape(p.tileNote);
  if (p.sideEffect) label += "\\nside effect";
  if (p.culled) label += "\\nculled";
  std::string attrs = "shape=box, style=\"rounded,filled\", fillcolor=\"#ffffff\"";
  if (p.culled) attrs = "shape=box, style=\"rounded,dotted\", color=grey60, fontcolor=grey50";
  return "  p" + std::to_string(i) + " [label=\"" + label + "\", " + attrs + "];\n";
}

// The node of resource i, or of its version v where it has several ("r3v1"): each version is
// its own node, and the versions of one resource share its fill colour, as they share its texture.
std::string nodeId(const Plan& plan, int r, int v) {
  const bool versioned = plan.resources[size_t(r)].versions.size() > 1;
  return "r" + std::to_string(r) + (versioned ? "v" + std::to_string(v) : "");
}

std::string resourceNode(const Plan& plan, size_t i, int v) {
  const PlanResource& r = plan.resources[i];
  std::string label = escape(versionLabel(r.name, r.versions.size(), v)) + "\\n" +
                      std::string(formatName(r.format)) + " " + std::to_string(r.width) + "x" +
                      std::to_string(r.height);
  if (v >= 0 && size_t(v) < r.versions.size())
    label += "\\n" + std::string(versionHowName(r.versions[size_t(v)].how));
  if (r.physical >= 0) {
    label += "\\nphysical #" + std::to_string(r.physical);
    // A storage of another format, which this resource sees through a view of its own.
    const bool viewed = size_t(r.physical) < plan.physical.size() &&
                        plan.physical[size_t(r.physical)].format != r.format;
    if (viewed) label += " (" + std::string(formatName(r.format)) + " view)";
  }
  if (r.imported) label += "\\nimported";
  if (r.history) label += "\\nhistory";
  std::string attrs;
  if (r.culled) {
    attrs = "style=dotted, color=grey60, fontcolor=grey50";
  } else if (r.physical >= 0) {
    attrs = "style=filled, fillcolor=\"" + std::string(kPalette[r.physical % kPaletteSize]) + "\"";
  } else {
    attrs = "style=filled, fillcolor=\"#eeeeee\"";
  }
  if (r.imported) attrs += ", peripheries=2";
  return "  " + nodeId(plan, int(i), v) + " [label=\"" + label + "\", shape=ellipse, " + attrs +
         "];\n";
}

// Resource i's node, or one node per version where it has several.
std::string resourceNodes(const Plan& plan, size_t i) {
  const size_t n = plan.resources[i].versions.size();
  if (n < 2) return resourceNode(plan, i, -1);
  std::string out;
  for (size_t v = 0; v < n; ++v) out += resourceNode(plan, i, int(v));
  return out;
}

bool validResource(const Plan& plan, int r) { return r >= 0 && r < int(plan.resources.size()); }

}  // namespace

std::string planToDot(const Plan& plan) {
  std::string out = "digraph plan {\n";
  out += "  graph [rankdir=LR, fontname=\"Helvetica\", label=\"plan " + std::to_string(plan.width) +
         "x" + std::to_string(plan.height) + ", aliasing by " +
         std::string(aliasStrategyName(plan.alias)) + "\", labelloc=t];\n";
  out += "  node [fontname=\"Helvetica\", fontsize=10];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (size_t i = 0; i < plan.passes.size(); ++i) out += passNode(plan, i);
  for (size_t i = 0; i < plan.resources.size(); ++i) {
    const PlanResource& r = plan.resources[i];
    if (r.parent >= 0) continue;  // drawn in its texture's cluster
    if (r.childCount() == 0) {
      out += resourceNodes(plan, i);
      continue;
    }
    // A texture with levels or layers: a box around the texture (read whole) and its leaves.
    out += "  subgraph cluster_r" + std::to_string(i) + " {\n    label=\"" + escape(r.name) + ": " +
           std::to_string(r.childCount()) + " subresources\", style=rounded, color=grey40;\n";
    out += resourceNodes(plan, i);
    for (int k = 0; k < r.childCount(); ++k) out += resourceNodes(plan, size_t(r.firstChild + k));
    out += "  }\n";
  }
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    const PlanPass& p = plan.passes[i];
    const std::string pass = "p" + std::to_string(i);
    const std::string grey = p.culled ? ", color=grey60" : "";
    for (int r : p.reads) {
      if (!validResource(plan, r)) continue;
      const bool history = plan.resources[size_t(r)].history;
      out += "  " + nodeId(plan, r, plan.versionReadBy(r, int(i))) + " -> " + pass +
             (history ? " [style=dashed, label=\"previous frame\"" + grey + "];\n"
                      : (p.culled ? " [color=grey60];\n" : ";\n"));
    }
    for (int r : p.writes) {
      if (!validResource(plan, r)) continue;
      out += "  " + pass + " -> " + nodeId(plan, r, versionMadeBy(plan, r, int(i))) +
             (p.culled ? " [color=grey60];\n" : ";\n");
    }
    // A modifier reads one version and writes the next, in place.
    for (int r : p.modifies) {
      if (!validResource(plan, r)) continue;
      const int made = versionMadeBy(plan, r, int(i));
      out +=
          "  " + nodeId(plan, r, made - 1) + " -> " + pass + " [label=\"modifies\"" + grey + "];\n";
      out += "  " + pass + " -> " + nodeId(plan, r, made) + " [style=bold" + grey + "];\n";
    }
  }
  out += "}\n";
  return out;
}

}  // namespace fx::graph
