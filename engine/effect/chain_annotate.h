// The last steps of chain expansion (chain_expand.cpp), once every pass exists: the ids that
// join passes, programs and resources, what the resources need and how the passes will run.
#pragma once

#include "engine/effect/program.h"

namespace fx::effect {

// Fills ExpandedChain::passPrograms, PassProgram::outputId and SamplerBinding::id from the names
// expansion used while building. Runs once, after the last pass and resource are added; an error
// means expansion itself is wrong.
[[nodiscard]] Status linkChain(ExpandedChain& chain);

// A pass output read with `filter: mipmap` gets a mip chain (ResourceDesc::mips) that the
// executor rebuilds after each write. Imports (the scene buffers) are not ours to give levels:
// they sample level 0, with a warning.
void markMipmappedReads(ExpandedChain& chain);

// The mode each pass runs in, and why (PassDesc::mode, modeReason): chosen here once, with
// `force` from --mode, and carried by the plan to the executor.
void annotateModes(ExpandedChain& chain, PassMode force);

// `chain` with every pass's mode chosen again under `force`, for callers that run one expansion
// in several modes (the effect tests, `fxgraph validate`). Compile the plan from the result.
[[nodiscard]] ExpandedChain withMode(ExpandedChain chain, PassMode force);

}  // namespace fx::effect
