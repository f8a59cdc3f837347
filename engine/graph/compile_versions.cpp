// Phase 1b, versions: which passes make which version of each resource (docs/compiler.md,
// "Versions").
//
// A resource's first version is its writer's (`writes`); every pass that lists it in `modifies`
// makes the next one, in declaration order. An import's first version is its incoming contents,
// so its writer makes a later version too, in declaration order with its modifiers: a pass
// declared before the writer reads what came in, not this frame's drawing. Readers see the
// version of the last writer declared before them, or the first version when none is, which
// keeps the single-writer rule's meaning: one writer and any readers, in any declaration order.
#include <algorithm>

#include "engine/graph/compile_state.h"

namespace fx::graph::detail {

void findVersions(CompileState& s) {
  const Graph& g = *s.graph;
  auto versionsOf = [&](int r) -> std::vector<int>& {
    if (!s.versioned) s.later.assign(s.resources.size(), {});
    s.versioned = true;
    return s.later[size_t(r)];
  };
  for (int p = 0; p < s.passCount(); ++p)
    for (int r : s.passModifies[size_t(p)]) {
      versionsOf(r).push_back(p);
      const ResourceDesc& res = *s.resources[size_t(r)];
      if (!res.imported && s.writer[size_t(r)] < 0)
        s.error(ErrorId::graph_modify_unwritten, g.passes[size_t(p)].loc,
                "pass " + quoted(g.passes[size_t(p)].name) + " modifies " + quoted(res.name) +
                    ", which no pass writes and which is not imported; the first pass to "
                    "produce it lists it in \"writes\"");
    }
  // An import's writer makes a version of its own only when something can see the one before:
  // a modifier, or a reader declared before the writer. Otherwise (the scene pass declared first,
  // say) every reader sees the writer's and the import needs no versions, which also keeps the
  // common case as cheap as before versions existed.
  for (int r = 0; r < s.resourceCount(); ++r) {
    const int w = s.writer[size_t(r)];
    if (w < 0 || !s.resources[size_t(r)]->imported) continue;
    const bool modified = s.versioned && !s.later[size_t(r)].empty();
    if (!modified && !s.readBeforeWriter[size_t(r)]) continue;
    std::vector<int>& later = versionsOf(r);
    later.insert(std::lower_bound(later.begin(), later.end(), w), w);
  }
}

}  // namespace fx::graph::detail

namespace fx::graph::detail {

// Runs after buildPlan, so positions in the plan are known. Costs nothing for a resource with one
// version; the benchmark's graphs have only the scene's imports here.
void describeVersions(const CompileState& s, Plan& plan) {
  if (!s.versioned) return;
  for (int r = 0; r < s.resourceCount(); ++r) {
    const std::vector<int>& later = s.later[size_t(r)];
    if (later.empty()) continue;
    const bool imported = s.resources[size_t(r)]->imported;
    std::vector<PlanVersion>& versions = plan.resources[size_t(r)].versions;
    versions.resize(later.size() + 1);
    versions[0].how = imported ? PlanVersion::How::incoming : PlanVersion::How::write;
    versions[0].writer = imported ? -1 : s.position[size_t(s.writer[size_t(r)])];
    for (size_t v = 1; v < versions.size(); ++v) {
      const int p = later[v - 1];
      versions[v].how =
          p == s.writer[size_t(r)] ? PlanVersion::How::write : PlanVersion::How::modify;
      versions[v].writer = s.position[size_t(p)];
    }
  }
  auto addReader = [&](int r, int i) {
    if (plan.resources[size_t(r)].versions.empty()) return;
    std::vector<int>& readers =
        plan.resources[size_t(r)]
            .versions[size_t(s.versionSeenBy(r, plan.passes[size_t(i)].declIndex))]
            .readers;
    if (readers.empty() || readers.back() != i) readers.push_back(i);
  };
  for (int i = 0; i < int(plan.passes.size()); ++i)
    for (int r : plan.passes[size_t(i)].reads) {
      addReader(r, i);
      // A texture read whole reads each of its levels and layers.
      const PlanResource& res = plan.resources[size_t(r)];
      for (int k = 0; k < res.childCount(); ++k) addReader(res.firstChild + k, i);
    }
  // One version worth showing only when something modifies the resource or reads an import's
  // incoming contents that this frame overwrites; otherwise the plan stays as it was.
  for (int r = 0; r < s.resourceCount(); ++r) {
    std::vector<PlanVersion>& versions = plan.resources[size_t(r)].versions;
    if (versions.empty()) continue;
    bool modified = false;
    for (const PlanVersion& v : versions) modified |= v.how == PlanVersion::How::modify;
    if (!modified && versions[0].readers.empty()) versions.clear();
  }
}

}  // namespace fx::graph::detail
