#include "engine/effect/chain_annotate.h"

#include <algorithm>

#include "engine/effect/glsl_wrap.h"

namespace fx::effect {

void markMipmappedReads(ExpandedChain& chain) {
  graph::Graph& g = chain.graph;
  for (const PassProgram& prog : chain.programs)
    for (const SamplerBinding& b : prog.samplers) {
      if (b.filter != Filter::mipmap || b.resource.empty()) continue;
      auto r = std::find_if(g.resources.begin(), g.resources.end(),
                            [&](const graph::ResourceDesc& d) { return d.name == b.resource; });
      if (r == g.resources.end()) continue;
      if (!r->imported) {
        r->mips = true;
        continue;
      }
      const std::string w = "'" + b.resource + "' is an import and has no mip levels; '" +
                            b.sampler + "' samples it like 'linear'";
      if (std::any_of(chain.warnings.begin(), chain.warnings.end(),
                      [&](const Warning& x) { return x.message == w; }))
        continue;
      SourceLoc at;
      for (const graph::PassDesc& gp : g.passes)
        if (gp.name == prog.pass) at = gp.loc;
      chain.warnings.push_back({at, w});
    }
}

void annotateModes(ExpandedChain& chain) {
  for (graph::PassDesc& gp : chain.graph.passes)
    for (const PassProgram& prog : chain.programs)
      if (prog.pass == gp.name) {
        gp.mode = chooseMode(prog, PassMode::auto_, &gp.modeReason) == ExecMode::compute
                      ? "compute"
                      : "fragment";
        if (gp.kind == graph::PassKind::masked)
          gp.modeReason = gp.reads.size() == 3 ? "stencil-tested composite" : "scissored composite";
      }
}

}  // namespace fx::effect
