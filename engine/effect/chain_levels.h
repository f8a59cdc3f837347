// Textures of levels in chains (docs/effect-format.md, "textures of levels"): the passes of an
// effect instance that declare "level": "TEXTURE.mip[EXPR]" write the mip levels of one
// texture, and those that declare "TEXTURE.layer[EXPR]" the array layers of one, allocated once,
// instead of a texture each. Each level or layer is a resource of the graph's own
// (`INSTANCE/TEXTURE.mip[k]`, `INSTANCE/TEXTURE.layer[j]`, docs/graph-format.md), which passes
// read and write as before.
#pragma once

#include <string>
#include <vector>

#include "engine/effect/program.h"

namespace fx::effect {

// One pass instance's output declared as a level or layer: `resource` is mip level `index` of
// `texture` (both graph names, "bloom/down[0]" and "bloom/down_levels"), or with `layer` its
// array layer `index`; `loc` is the "level" value.
struct LevelWrite {
  std::string texture;
  long index = 0;
  std::string resource;
  SourceLoc loc;
  bool layer = false;
};

// Makes each texture of `writes` one resource of levels (or of layers), declared where its
// level 0 (layer 0) was, with that resource's format and size, and renames every pass read and
// write, program output and sampler, graph output and relative size that names a level resource
// to the level's name. A texture that gets one level or layer only stays the ordinary resource
// it was. The chain is not linked again (the caller runs linkChain). The writes of one texture
// are all levels or all layers (effect_check.cpp reports a mix when the effect loads).
//
// Errors, all of them at once, leave `chain` unchanged: a level outside 0 ..
// graph::kMaxTextureLevels - 1, a level written twice, a level below the highest that no pass
// writes (effect_level_index; for layers, 0 .. graph::kMaxTextureLayers - 1 and
// effect_layer_index); a level or layer that is `result`, the instance's result
// (effect_level_use); a level whose size is not that of the level above it halved, at every
// viewport size (effect_level_size): its relative sizes must lead by halvings (scales of
// 2^-m) to where level 0's lead, k halvings more per axis; a layer whose size is not layer 0's
// at every viewport size (effect_layer_size): the same root and the same halvings.
[[nodiscard]] Status packLevels(ExpandedChain& chain, const std::vector<LevelWrite>& writes,
                                const std::string& result);

}  // namespace fx::effect
