// Internal to the compiler: the state that compile() threads through its phases.
//
// compile() (compile.cpp) runs the phases below in order. Each phase lives in its own file,
// reads what earlier phases left here and adds its own results, like Filament's frame graph:
//
//   validate   compile_validate.cpp   names -> indices, structural checks       (collects errors)
//              compile_subresources.cpp  the leaves of textures with levels or layers
//   versions   compile_versions.cpp   the passes that make each resource's versions (errors)
//   sizes      compile_sizes.cpp      resolve every resource's width x height   (collects errors)
//   order      compile_order.cpp      dependency edges, topological order, cycles (collects errors)
//   cull       compile_cull.cpp       live passes and resources
//   lifetimes  compile_lifetimes.cpp  first/last live pass using each resource
//   alias      compile_alias.cpp      physical textures, memory totals
//
// The first three phases always all run so that one compile reports every problem; the rest run
// only on a valid graph. Resources and passes are addressed by index everywhere: resource i is
// Plan::resources[i]; pass p is Graph::passes[p] (declaration index) until the plan is built.
#pragma once

#include <algorithm>
#include <deque>
#include <string_view>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/error_ids.h"
#include "engine/graph/graph.h"
#include "engine/graph/name_table.h"
#include "engine/graph/plan.h"

namespace fx::graph::detail {

struct CompileState {
  const Graph* graph = nullptr;
  int viewportWidth = 0, viewportHeight = 0;

  // validate: the resource table. Graph::resources in declaration order, then any standard import
  // (importedDefaults()) that passes or outputs name without declaring it.
  std::vector<ResourceDesc> implicitImports;
  std::vector<const ResourceDesc*> resources;
  NameTable resourceIndex;  // first declaration wins
  // Per pass, unknown names dropped. buildPlan moves them into the plan.
  std::vector<std::vector<int>> passReads, passWrites, passModifies;
  std::vector<int> writer;   // per resource: declaration index of its `writes` pass, -1 for none
  std::vector<int> outputs;  // resource indices of Graph::outputs that exist

  // subresources (compile_subresources.cpp), only where some texture declares levels or layers
  // above 1 (`subresourced`). Its leaves follow the declared resources in `resources`, before
  // the implicit imports (graph::leafResourceId relies on it); their
  // descriptors live in `leaves` (a deque: the resource table keeps pointers and the name table
  // views of their names). The phases see a pass that names such a texture whole as naming each
  // of its leaves; written* keep the pass's lists as written (empty where they are the same),
  // which is what the plan shows.
  bool subresourced = false;
  std::deque<ResourceDesc> leaves;
  std::vector<int> firstLeaf;  // per resource: its first leaf, -1 for none
  std::vector<int> parentOf;   // per resource: a leaf's texture, -1 for none
  std::vector<std::vector<int>> writtenReads, writtenWrites, writtenModifies;

  // versions: per resource, the passes that make versions 1, 2, ... in declaration order: its
  // modifiers, and for an import also its writer (version 0 of an import is its incoming
  // contents, of any other resource the writer's). Empty for a resource with one version, and
  // not allocated at all when no resource has two (`versioned`).
  std::vector<std::vector<int>> later;
  bool versioned = false;  // some resource has later versions; else the one-version fast paths
  // validate: per resource, 1 for an import that a pass declared before its writer reads.
  std::vector<char> readBeforeWriter;

  // sizes
  std::vector<int> width, height;  // 0 where resolution failed

  // order
  std::vector<int> order;     // declaration indices in execution order (empty on a cycle)
  std::vector<int> position;  // declaration index -> position in `order`

  // cull
  std::vector<char> passLive;      // per declaration index
  std::vector<char> resourceLive;  // per resource

  Errors errors;

  // The version of resource r that pass p (a declaration index) reads or modifies: the number
  // of later versions declared before p.
  [[nodiscard]] int versionSeenBy(int r, int p) const {
    const std::vector<int>& l = later[size_t(r)];
    return int(std::lower_bound(l.begin(), l.end(), p) - l.begin());
  }
  // The pass that made version v of r; -1 for an import's incoming contents or no writer.
  [[nodiscard]] int producer(int r, int v) const {
    if (v > 0) return later[size_t(r)][size_t(v - 1)];
    return resources[size_t(r)]->imported ? -1 : writer[size_t(r)];
  }
  // The pass whose version of r pass p reads (or modifies); -1 for none.
  [[nodiscard]] int producerFor(int r, int p) const {
    return !versioned || later[size_t(r)].empty() ? writer[size_t(r)]
                                                  : producer(r, versionSeenBy(r, p));
  }
  // The pass that made r's last version: what an output of r is.
  [[nodiscard]] int lastProducer(int r) const {
    return !versioned || later[size_t(r)].empty() ? writer[size_t(r)] : later[size_t(r)].back();
  }

  [[nodiscard]] int leafCount(int r) const {
    const ResourceDesc& res = *resources[size_t(r)];
    return subresourced && firstLeaf[size_t(r)] >= 0 ? res.levels * res.layers : 0;
  }
  [[nodiscard]] int passCount() const { return int(graph->passes.size()); }
  [[nodiscard]] int resourceCount() const { return int(resources.size()); }
  void error(ErrorId id, const SourceLoc& loc, std::string message) {
    errors.push_back(makeError(id, loc, std::move(message)));
  }
};

// Each returns nothing: problems go to state.errors.
void validate(CompileState& state);
// Subresources, called by validate and resolveSizes (compile_subresources.cpp): the leaves join
// the resource table; a pass's lists name leaves where it names a texture whole; a name that
// looks like a leaf but is none gets its own error; level counts are checked against sizes.
void declareLeaves(CompileState& state);
void expandWholeAccess(CompileState& state, int pass);
bool reportUnknownLeaf(CompileState& state, const PassDesc& pass, const char* verb,
                       const std::string& name);
void checkLevelCounts(CompileState& state);
// A pass that writes a leaf while another writes its texture whole: true when reported.
bool reportMixedWriters(CompileState& state, int pass, int otherWriter, int leaf);
void findVersions(CompileState& state);
void resolveSizes(CompileState& state);
void orderPasses(CompileState& state);
void cull(CompileState& state);

// The plan-building phases run on a valid graph and fill `plan` (passes already in order).
// buildPlan moves the state's per-pass read and write lists into the plan: later phases read the
// plan's.
void buildPlan(CompileState& state, Plan& plan);
void computeLifetimes(const CompileState& state, Plan& plan);
// A texture with leaves: its lifetime spans theirs (after computeLifetimes), and its leaves share
// its physical texture (after allocatePhysical).
void spanLeaves(Plan& plan);
void placeLeaves(Plan& plan);
void allocatePhysical(Plan& plan);
// PlanResource::versions, where versions matter, and Plan::notes.
void describeVersions(const CompileState& state, Plan& plan);
void addNotes(const CompileState& state, Plan& plan);

// "'name'" for messages.
[[nodiscard]] std::string quoted(std::string_view name);

}  // namespace fx::graph::detail
