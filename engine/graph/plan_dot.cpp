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
  if (!p.fused.empty()) label += "\\nfused " + std::to_string(p.fused.size()) + " passes";
  if (!p.fuseNote.empty()) label += "\\n" + escape(p.fuseNote);
  if (!p.tileNote.empty()) label += "\\n" + escape(p.tileNote);
  if (p.sideEffect) label += "\\nside effect";
  if (p.culled) label += "\\nculled";
  std::string attrs = "shape=box, style=\"rounded,filled\", fillcolor=\"#ffffff\"";
  if (p.culled) attrs = "shape=box, style=\"rounded,dotted\", color=grey60, fontcolor=grey50";
  return "  p" + std::to_string(i) + " [label=\"" + label + "\", " + attrs + "];\n";
}

std::string resourceNode(const Plan& plan, size_t i) {
  const PlanResource& r = plan.resources[i];
  std::string label = escape(r.name) + "\\n" + std::string(formatName(r.format)) + " " +
                      std::to_string(r.width) + "x" + std::to_string(r.height);
  if (r.physical >= 0) label += "\\nphysical #" + std::to_string(r.physical);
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
  return "  r" + std::to_string(i) + " [label=\"" + label + "\", shape=ellipse, " + attrs + "];\n";
}

bool validResource(const Plan& plan, int r) { return r >= 0 && r < int(plan.resources.size()); }

}  // namespace

std::string planToDot(const Plan& plan) {
  std::string out = "digraph plan {\n";
  out += "  graph [rankdir=LR, fontname=\"Helvetica\", label=\"plan " + std::to_string(plan.width) +
         "x" + std::to_string(plan.height) + "\", labelloc=t];\n";
  out += "  node [fontname=\"Helvetica\", fontsize=10];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (size_t i = 0; i < plan.passes.size(); ++i) out += passNode(plan, i);
  for (size_t i = 0; i < plan.resources.size(); ++i) out += resourceNode(plan, i);
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    const PlanPass& p = plan.passes[i];
    const std::string pass = "p" + std::to_string(i);
    const std::string grey = p.culled ? ", color=grey60" : "";
    for (int r : p.reads) {
      if (!validResource(plan, r)) continue;
      const bool history = plan.resources[size_t(r)].history;
      out += "  r" + std::to_string(r) + " -> " + pass +
             (history ? " [style=dashed, label=\"previous frame\"" + grey + "];\n"
                      : (p.culled ? " [color=grey60];\n" : ";\n"));
    }
    for (int r : p.writes) {
      if (!validResource(plan, r)) continue;
      out += "  " + pass + " -> r" + std::to_string(r) + (p.culled ? " [color=grey60];\n" : ";\n");
    }
  }
  out += "}\n";
  return out;
}

}  // namespace fx::graph
