// The last steps of chain expansion (chain_expand.cpp), once every pass exists: what the
// resources need and how the passes will run.
#pragma once

#include "engine/effect/program.h"

namespace fx::effect {

// A pass output read with `filter: mipmap` gets a mip chain (ResourceDesc::mips) that the
// executor rebuilds after each write. Imports (the scene buffers) are not ours to give levels:
// they sample level 0, with a warning.
void markMipmappedReads(ExpandedChain& chain);

// The mode each pass runs in by default, and why, for the plan (the executor decides the same
// way through chooseMode()).
void annotateModes(ExpandedChain& chain);

}  // namespace fx::effect
