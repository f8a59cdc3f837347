#include "engine/effect/chain_annotate.h"
#include "engine/core/error_ids.h"

#include <algorithm>
#include <unordered_map>

#include "engine/effect/chain_tile.h"
#include "engine/effect/glsl_wrap.h"
#include "engine/graph/subresource.h"

namespace fx::effect {

Status linkChain(ExpandedChain& chain) {
  const graph::Graph& g = chain.graph;
  // The one place where names become indices: every later step, and the executor, joins by id.
  std::unordered_map<std::string, int32_t> resources, passes;
  for (size_t r = 0; r < g.resources.size(); ++r)
    resources.emplace(g.resources[r].name, int32_t(r));
  for (size_t p = 0; p < g.passes.size(); ++p) passes.emplace(g.passes[p].name, int32_t(p));
  auto resource = [&](const std::string& name) {
    auto it = resources.find(name);
    // A mip level or layer (chain_levels.h) is a resource of the plan, not of the graph.
    return it != resources.end() ? graph::ResourceId{it->second} : graph::leafResourceId(g, name);
  };
  Errors errors;
  chain.passPrograms.assign(g.passes.size(), ProgramId{});
  for (size_t k = 0; k < chain.programs.size(); ++k) {
    PassProgram& prog = chain.programs[k];
    auto pass = passes.find(prog.pass);
    prog.outputId = resource(prog.output);
    if (pass == passes.end() || !prog.outputId.valid())
      errors.push_back(
          makeError(ErrorId::expand_link_internal, {g.file, 0, 0},
                    "program '" + prog.pass + "' has no graph pass or output (internal)"));
    else
      chain.passPrograms[size_t(pass->second)] = ProgramId{int32_t(k)};
    for (SamplerBinding& b : prog.samplers)
      if (!b.resource.empty()) b.id = resource(b.resource);
  }
  if (!errors.empty()) return errors;
  return Ok{};
}

void markMipmappedReads(ExpandedChain& chain) {
  graph::Graph& g = chain.graph;
  for (size_t p = 0; p < g.passes.size(); ++p) {
    const PassProgram* prog = chain.programOf(int(p));
    if (!prog) continue;
    for (const SamplerBinding& b : prog->samplers) {
      if (b.filter != Filter::mipmap || !b.id.valid()) continue;
      graph::ResourceDesc& r = g.resources[size_t(b.id.index)];
      if (!r.imported) {
        r.mips = true;
        continue;
      }
      const std::string w = "'" + b.resource + "' is an import and has no mip levels; '" +
                            b.sampler + "' samples it like 'linear'";
      if (std::none_of(chain.warnings.begin(), chain.warnings.end(),
                       [&](const Warning& x) { return x.message == w; }))
        chain.warnings.push_back({g.passes[p].loc, w});
    }
  }
}

void annotateModes(ExpandedChain& chain, PassMode force) {
  for (size_t p = 0; p < chain.graph.passes.size(); ++p) {
    const PassProgram* prog = chain.programOf(int(p));
    if (!prog) continue;
    graph::PassDesc& gp = chain.graph.passes[p];
    if (prog->composite) {
      // A masked composite draws with the stencil test (an area's with the scissor alone), which
      // only a fragment pass has; --mode does not change that.
      gp.mode = PassMode::fragment;
      gp.modeReason = chain.regions[size_t(prog->region.index)].area ? "scissored composite"
                                                                     : "stencil-tested composite";
      continue;
    }
    gp.mode = chooseMode(*prog, force, &gp.modeReason);
  }
}

ExpandedChain withMode(ExpandedChain chain, PassMode force) {
  annotateModes(chain, force);
  annotateTiles(chain);
  return chain;
}

}  // namespace fx::effect
