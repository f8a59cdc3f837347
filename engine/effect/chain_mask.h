// Masked chain entries (DESIGN: "Polygon and area post-processing"). An entry with "mask": NAME
// expands, around its effect's passes, to
//   INSTANCE/mask       kind mask: rasterises the scene mask NAME into INSTANCE/stencil
//                       (depth-stencil), depth-tested against scene.depth
//   INSTANCE/composite  kind masked, fragment: INSTANCE/masked = the previous chain value, with
//                       the effect's result drawn where the stencil is kMaskStencilValue
// The effect's own passes read their input everywhere, so a blur at the mask's edge is correct.
#pragma once

#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/effect/chain.h"
#include "engine/effect/program.h"

namespace fx::effect {

inline constexpr int kMaskStencilValue = 1;

// Samplers of the composite program: the previous value and the effect's result.
inline constexpr const char* kMaskedPrevious = "fx_masked_previous";
inline constexpr const char* kMaskedResult = "fx_masked_result";
// The composite's int uniform: 0 draws the previous value, 1 the effect's result.
inline constexpr const char* kMaskedInside = "fx_masked_inside";

// Ok, or an error at the entry: the scene has no masks at all, or none of this name (with a
// suggestion).
[[nodiscard]] Status checkMaskName(const ChainEntry& entry, const std::vector<std::string>& masks);

// Appends the mask and composite passes of `instance` to `out` and returns the composite's
// result. `previous` is the chain value before the entry, `result` the effect's.
std::string addMaskedComposite(ExpandedChain& out, const ChainEntry& entry,
                               const std::string& instance, const std::string& previous,
                               const std::string& result, graph::Format format);

}  // namespace fx::effect
