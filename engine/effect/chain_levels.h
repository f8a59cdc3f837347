// Packing a chain's resources into the mip levels of one texture (docs/compiler.md,
// "Subresources"): a pyramid of N textures becomes one allocation of N levels, each level a
// resource of its own (`name.mip[k]`) that passes read and write as before.
#pragma once

#include <string>
#include <vector>

#include "engine/effect/program.h"
#include "engine/graph/plan.h"

namespace fx::effect {

// Makes `names[k]` level k of a new texture `texture`, declared where names[0] was, with its
// format and size. Every pass, program, output and relative size that names one of them names
// the level instead, and the chain is linked again (linkChain). `plan` is the chain's plan as it
// is, which shows that the sizes are a mip chain: names[k] must be max(1, floor(side / 2^k)) of
// names[0], all of one format, none imported, history or mipmapped. An error leaves `chain`
// unchanged.
[[nodiscard]] Status packLevels(ExpandedChain& chain, const graph::Plan& plan,
                                const std::vector<std::string>& names, const std::string& texture);

}  // namespace fx::effect
