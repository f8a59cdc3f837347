// Explanations for `fxgraph plan --why NAME` (plan_why.h). Everything is derived from the plan:
// a pass's writes and the passes that read the version it made say why it runs or is culled, the
// lifetimes and physical textures say why a resource shares its texture or does not.
#include "engine/graph/plan_why.h"

#include <algorithm>

#include "engine/core/error_ids.h"
#include "engine/core/names.h"

namespace fx::graph {
namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

std::string passRef(const Plan& plan, int i) {
  return q(plan.passes[size_t(i)].name) + " (#" + std::to_string(i) + ")";
}

std::string span(const PlanResource& r) {
  return std::to_string(r.first) + ".." + std::to_string(r.last);
}

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// The passes other than i that read or modify the version of r that pass i made.
std::vector<int> readersOf(const Plan& plan, int r, int i) {
  const PlanResource& res = plan.resources[size_t(r)];
  std::vector<int> out;
  if (res.versions.empty()) {
    // A pass that reads a level's texture whole reads the level too.
    for (int p = 0; p < int(plan.passes.size()); ++p)
      if (p != i && (contains(plan.passes[size_t(p)].reads, r) ||
                     (res.parent >= 0 && contains(plan.passes[size_t(p)].reads, res.parent))))
        out.push_back(p);
    return out;
  }
  const size_t v = size_t(versionMadeBy(plan, r, i));
  out = res.versions[v].readers;
  if (v + 1 < res.versions.size() && res.versions[v + 1].how == PlanVersion::How::modify)
    out.push_back(res.versions[v + 1].writer);
  return out;
}

// What pass p writes or modifies; a texture written whole as each of its levels and layers,
// which are what readers read.
std::vector<int> writtenBy(const Plan& plan, const PlanPass& p) {
  std::vector<int> out;
  for (const std::vector<int>* list : {&p.writes, &p.modifies})
    for (int r : *list) {
      const PlanResource& res = plan.resources[size_t(r)];
      if (res.childCount() == 0) out.push_back(r);
      for (int k = 0; k < res.childCount(); ++k) out.push_back(res.firstChild + k);
    }
  return out;
}

std::string label(const Plan& plan, int r, int i) {
  const PlanResource& res = plan.resources[size_t(r)];
  return q(versionLabel(res.name, res.versions.size(), versionMadeBy(plan, r, i)));
}

// Lines under a culled pass: for each thing it writes, who reads it, down to "read by no pass".
void culledReasons(const Plan& plan, int i, int depth, std::vector<char>& seen, std::string& out) {
  const std::string pad(size_t(2 * depth + 2), ' ');
  for (int r : writtenBy(plan, plan.passes[size_t(i)])) {
    const PlanResource& res = plan.resources[size_t(r)];
    const std::vector<int> readers = readersOf(plan, r, i);
    if (readers.empty()) {
      std::string why = pad + label(plan, r, i) + " is read by no pass";
      const size_t v = size_t(versionMadeBy(plan, r, i));
      if (v + 1 < res.versions.size())
        why += " before " + passRef(plan, res.versions[v + 1].writer) + " overwrites it";
      else if (res.imported && !contains(plan.outputs, r))
        why += " (an import that is not an output)";
      out += why + "\n";
      continue;
    }
    for (int p : readers) {
      const bool again = seen[size_t(p)];
      out += pad + label(plan, r, i) + " is read by " + passRef(plan, p) + ", which is culled" +
             (again ? " (see above)\n" : ":\n");
      if (again) continue;
      seen[size_t(p)] = 1;
      culledReasons(plan, p, depth + 1, seen, out);
    }
  }
}

// Lines under a live pass: one path of reasons to the output or side effect that keeps it.
void keptReasons(const Plan& plan, int i, int depth, std::vector<char>& seen, std::string& out) {
  const std::string pad(size_t(2 * depth + 2), ' ');
  const PlanPass& pass = plan.passes[size_t(i)];
  if (pass.sideEffect) {
    out += pad + "it is a side effect\n";
    return;
  }
  for (int r : writtenBy(plan, pass)) {
    const PlanResource& res = plan.resources[size_t(r)];
    const bool last = res.versions.empty() || res.versions.back().writer == i;
    if (last && contains(plan.outputs, r)) {
      out += pad + "it writes output " + label(plan, r, i) + "\n";
      return;
    }
  }
  for (int r : writtenBy(plan, pass))
    for (int p : readersOf(plan, r, i)) {
      if (plan.passes[size_t(p)].culled || seen[size_t(p)]) continue;
      seen[size_t(p)] = 1;
      const char* when = plan.resources[size_t(r)].history ? ", read next frame by " : ", read by ";
      out += pad + "it writes " + label(plan, r, i) + when + passRef(plan, p) + ", which runs:\n";
      keptReasons(plan, p, depth + 1, seen, out);
      return;
    }
  out += pad + "it is kept by a pass explained above\n";
}

std::string explainPass(const Plan& plan, int i) {
  std::vector<char> seen(plan.passes.size(), 0);
  seen[size_t(i)] = 1;
  std::string out;
  if (plan.passes[size_t(i)].culled) {
    out = "pass " + passRef(plan, i) +
          " is culled: nothing that reaches an output or a side effect reads what it writes\n";
    culledReasons(plan, i, 0, seen, out);
  } else {
    out = "pass " + passRef(plan, i) + " runs:\n";
    keptReasons(plan, i, 0, seen, out);
  }
  return out;
}

std::string versionsLine(const Plan& plan, const PlanResource& res) {
  std::string out = "  versions:";
  for (size_t v = 0; v < res.versions.size(); ++v) {
    const PlanVersion& version = res.versions[v];
    out += (v ? "; @" : " @") + std::to_string(v) + " ";
    if (version.how == PlanVersion::How::incoming)
      out += "incoming";
    else
      out += std::string(version.how == PlanVersion::How::modify ? "modified" : "written") +
             " by " + passRef(plan, version.writer);
    std::vector<std::string> readers;
    for (int p : version.readers) readers.push_back(passRef(plan, p));
    out += readers.empty() ? ", read by none" : ", read by " + joinNames(readers);
  }
  return out + "\n";
}

// Which resources share r's texture, and why each other one of its descriptor does not.
std::string aliasLines(const Plan& plan, int r) {
  const PlanResource& res = plan.resources[size_t(r)];
  const bool viewClass = plan.alias == AliasStrategy::viewClass;
  std::string out = "  physical #" + std::to_string(res.physical);
  int otherDescriptor = 0;
  std::string shared, notShared;
  for (int o = 0; o < int(plan.resources.size()); ++o) {
    const PlanResource& other = plan.resources[size_t(o)];
    if (o == r || other.culled || other.imported || other.parent >= 0) continue;
    const bool sameClass =
        viewClass ? sameViewClass(other.format, res.format) : other.format == res.format;
    // A texture's size includes its level and layer counts.
    if (other.history || !sameClass || other.width != res.width || other.height != res.height ||
        other.mips != res.mips || other.levels != res.levels || other.layers != res.layers) {
      ++otherDescriptor;
      continue;
    }
    const std::string who = "  " + q(other.name) + " (" + span(other) + ")";
    if (other.physical == res.physical) {
      shared += who + " shares it: their lifetimes are disjoint" +
                (other.format == res.format
                     ? std::string()
                     : ", and " + std::string(formatName(other.format)) + " and " +
                           std::string(formatName(res.format)) + " are both in the " +
                           std::to_string(viewClassBits(res.format)) +
                           "-bit view class, so one storage serves both through texture views") +
                "\n";
    } else if (other.last >= res.first && res.last >= other.first) {
      notShared += who + " does not: both are alive at pass " +
                   std::to_string(std::max(res.first, other.first)) + "\n";
    } else {
      notShared += who + " does not, though disjoint: it went to #" +
                   std::to_string(other.physical) +
                   ", the lowest free texture of the class when the later one started\n";
    }
  }
  out += shared.empty() ? ", its own\n" : "\n" + shared;
  out += notShared;
  if (otherDescriptor > 0)
    out += "  " + std::to_string(otherDescriptor) +
           (viewClass ? " other live resources have another view class, size or history, so they "
                        "cannot share\n"
                      : " other live resources have another format, size or history, so they "
                        "cannot share\n");
  return out;
}

std::string explainResource(const Plan& plan, int r) {
  const PlanResource& res = plan.resources[size_t(r)];
  std::string out = "resource " + q(res.name) + " (" + std::string(formatName(res.format)) + " " +
                    std::to_string(res.width) + "x" + std::to_string(res.height) + ")";
  if (res.culled) {
    out += " is culled: no live pass reads or writes it\n";
    std::vector<char> seen(plan.passes.size(), 0);
    for (int p = 0; p < int(plan.passes.size()); ++p)
      if (contains(writtenBy(plan, plan.passes[size_t(p)]), r)) {
        seen[size_t(p)] = 1;
        out += "  written by " + passRef(plan, p) + ", which is culled:\n";
        culledReasons(plan, p, 1, seen, out);
      }
    return out;
  }
  out += ": lifetime " + span(res) + "\n";
  if (res.versions.size() > 1) out += versionsLine(plan, res);
  if (res.imported)
    return out + "  imported: owned outside the graph, so no texture is allocated\n";
  if (res.history)
    return out + "  history: read next frame, so it has its own double-buffered texture #" +
           std::to_string(res.physical) + ", shared with nothing\n";
  if (res.parent >= 0) {
    const PlanResource& tex = plan.resources[size_t(res.parent)];
    return out + "  a subresource of " + q(tex.name) + " (" + span(tex) +
           "), placed with its texture on physical #" + std::to_string(res.physical) +
           "; see --why " + tex.name + "\n";
  }
  if (res.childCount() > 0) {
    std::vector<std::string> leaves;
    for (int k = 0; k < res.childCount(); ++k) {
      const PlanResource& leaf = plan.resources[size_t(res.firstChild + k)];
      leaves.push_back(q(leaf.name) + (leaf.culled ? " culled" : " " + span(leaf)));
    }
    out += "  " + std::to_string(leaves.size()) +
           " subresources, one texture spanning their lifetimes: " + joinNames(leaves) + "\n";
  }
  return out + aliasLines(plan, r);
}

}  // namespace

Result<std::string> explainInPlan(const Plan& plan, const std::string& name) {
  const int pass = plan.findPass(name);
  const int resource = plan.findResource(name);
  if (pass < 0 && resource < 0) {
    std::vector<std::string> names;
    for (const PlanPass& p : plan.passes) names.push_back(p.name);
    for (const PlanResource& r : plan.resources) names.push_back(r.name);
    return makeError(
        ErrorId::graph_why_unknown, SourceLoc{},
        "--why " + q(name) + ": no pass or resource of that name" + didYouMean(name, names));
  }
  std::string out;
  if (pass >= 0) out += explainPass(plan, pass);
  if (resource >= 0) out += explainResource(plan, resource);
  return out;
}

}  // namespace fx::graph
