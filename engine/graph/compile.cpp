// compile(): runs the phases of compile_state.h in order and assembles the Plan.
//
// validate, versions, sizes and order always all run, so a broken graph reports every problem at
// once, sorted by location; the plan-building phases (cull, lifetimes, alias, notes) run only on a
// valid graph.
#include <algorithm>
#include <tuple>

#include "engine/graph/compile_state.h"
#include "engine/graph/subresource.h"

namespace fx::graph {
namespace detail {

// The levels texture `r` allocates: its declared ones, or for a texture whose levels may pass
// its size's full mip chain, those of the chain (checkLevelCounts reports the others).
int storedLevels(const CompileState& s, int r) {
  const ResourceDesc& desc = *s.resources[size_t(r)];
  if (!desc.levelsPastChain || desc.layers > 1) return desc.levels;
  return std::min(desc.levels, fullMipLevels(s.width[size_t(r)], s.height[size_t(r)]));
}

void buildPlan(CompileState& s, Plan& plan) {
  plan.width = s.viewportWidth;
  plan.height = s.viewportHeight;
  plan.resources.reserve(s.resources.size());
  for (int r = 0; r < s.resourceCount(); ++r) {
    const ResourceDesc& desc = *s.resources[r];
    PlanResource& res = plan.resources.emplace_back();
    res.name = desc.name;
    res.format = desc.format;
    res.width = s.width[r];
    res.height = s.height[r];
    res.history = desc.history;
    res.imported = desc.imported;
    res.mips = desc.mips && !desc.imported;
    res.culled = !s.resourceLive[r];
    res.loc = desc.loc;
    if (!s.subresourced) continue;
    if (s.firstLeaf[size_t(r)] >= 0) {
      res.levels = std::min(desc.levels, storedLevels(s, r));
      res.layers = desc.layers;
      res.firstChild = s.firstLeaf[size_t(r)];
    }
    if (const int t = s.parentOf[size_t(r)]; t >= 0) {
      const int k = r - s.firstLeaf[size_t(t)];
      const int levels = s.resources[size_t(t)]->levels;
      // A level past the texture's stored ones (ResourceDesc::levelsPastChain) is a resource of
      // its own.
      if (k % levels < storedLevels(s, t)) {
        res.parent = t;
        res.mip = k % levels;
        res.layer = k / levels;
      }
    }
  }
  // The plan shows a pass's lists as written: a texture named whole stays one name.
  auto asWritten = [&](std::vector<std::vector<int>>& written, std::vector<int>& lists, int p) {
    if (!written.empty() && !written[size_t(p)].empty()) return std::move(written[size_t(p)]);
    return std::move(lists);
  };
  plan.passes.reserve(s.order.size());
  for (int p : s.order) {
    const PassDesc& desc = s.graph->passes[p];
    PlanPass& pass = plan.passes.emplace_back();
    pass.name = desc.name;
    pass.effect = desc.effect;
    pass.kind = desc.kind;
    pass.reads = asWritten(s.writtenReads, s.passReads[p], p);
    pass.writes = asWritten(s.writtenWrites, s.passWrites[p], p);
    pass.modifies = asWritten(s.writtenModifies, s.passModifies[p], p);
    pass.culled = !s.passLive[p];
    pass.sideEffect = desc.sideEffect;
    pass.mode = desc.mode;
    pass.modeReason = desc.modeReason;
    pass.fused = desc.fused;
    pass.fuseNote = desc.fuseNote;
    pass.tileNote = desc.tileNote;
    pass.declIndex = p;
    pass.loc = desc.loc;
  }
}

namespace {

// Imported scene.* buffers that a live pass reads or modifies: what the scene pass has to render.
std::vector<std::string> sceneBuffers(const Plan& plan) {
  std::vector<char> read(plan.resources.size(), 0);
  for (const PlanPass& pass : plan.passes)
    if (!pass.culled) {
      for (int r : pass.reads) read[r] = 1;
      for (int r : pass.modifies) read[r] = 1;
    }
  std::vector<std::string> names;
  for (size_t r = 0; r < plan.resources.size(); ++r) {
    const PlanResource& res = plan.resources[r];
    if (read[r] && res.imported && res.name.compare(0, 6, "scene.") == 0) names.push_back(res.name);
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

void sortByLocation(Errors& errors) {
  std::stable_sort(errors.begin(), errors.end(), [](const Error& a, const Error& b) {
    return std::tie(a.loc.file, a.loc.line, a.loc.col) <
           std::tie(b.loc.file, b.loc.line, b.loc.col);
  });
}

}  // namespace
}  // namespace detail

Result<Plan> compile(const Graph& graph, const CompileOptions& options) {
  detail::CompileState s;
  s.graph = &graph;
  s.viewportWidth = options.viewportWidth > 0 ? options.viewportWidth : graph.viewportWidth;
  s.viewportHeight = options.viewportHeight > 0 ? options.viewportHeight : graph.viewportHeight;

  detail::validate(s);
  detail::findVersions(s);
  detail::resolveSizes(s);
  detail::orderPasses(s);
  if (!s.errors.empty()) {
    detail::sortByLocation(s.errors);
    return std::move(s.errors);
  }

  detail::cull(s);
  Plan plan;
  plan.alias = options.alias;
  detail::buildPlan(s, plan);
  plan.outputs = s.outputs;
  detail::describeVersions(s, plan);
  detail::computeLifetimes(s, plan);
  if (s.subresourced) detail::spanLeaves(plan);
  detail::allocatePhysical(plan);
  if (s.subresourced) detail::placeLeaves(plan);
  plan.sceneBuffers = detail::sceneBuffers(plan);
  detail::addNotes(s, plan);
  return plan;
}

}  // namespace fx::graph
