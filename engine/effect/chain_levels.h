// Textures of levels in chains (docs/effect-format.md, "textures of levels"): the passes of an
// effect instance that declare "level": "TEXTURE.mip[EXPR]" write the mip levels of one
// texture, allocated once, instead of a texture each. Each level is a resource of the graph's
// own (`INSTANCE/TEXTURE.mip[k]`, docs/graph-format.md), which passes read and write as before.
#pragma once

#include <string>
#include <vector>

#include "engine/effect/program.h"

namespace fx::effect {

// One pass instance's output declared as a level: `resource` is level `level` of `texture`
// (both graph names, "bloom/down[0]" and "bloom/down_levels"); `loc` is the "level" value.
struct LevelWrite {
  std::string texture;
  long level = 0;
  std::string resource;
  SourceLoc loc;
};

// Makes each texture of `writes` one resource of levels, declared where its level 0 was, with
// that resource's format and size, and renames every pass read and write, program output and
// sampler, graph output and relative size that names a level resource to the level's name. A
// texture that gets one level only stays the ordinary resource it was. The chain is not linked
// again (the caller runs linkChain).
//
// Errors, all of them at once, leave `chain` unchanged: a level outside 0 ..
// graph::kMaxTextureLevels - 1, a level written twice, a level below the highest that no pass
// writes (effect_level_index); a level that is `result`, the instance's result
// (effect_level_use); a level whose size is not that of the level above it halved, at every
// viewport size (effect_level_size): its relative sizes must lead by halvings (scales of
// 2^-m) to where level 0's lead, k halvings more per axis.
[[nodiscard]] Status packLevels(ExpandedChain& chain, const std::vector<LevelWrite>& writes,
                                const std::string& result);

}  // namespace fx::effect
