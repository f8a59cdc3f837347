// Masked and area chain entries (docs/masks.md, "What an entry expands to").
//
// An entry with "mask": NAME or "area": {...} is confined to a screen region. It expands to
//   masks              kind mask, one for the whole chain, first after the scene pass: draws
//                      every mask the chain uses into masks/stencil (depth24_stencil8), mask i
//                      with stencil value i + 1, depth-tested against scene.depth so a hidden
//                      part of an opening stays hidden. Area entries need no stencil.
//   INSTANCE/...       the effect's own passes, unchanged: they read their input everywhere, so
//                      a blur at the mask's edge uses real neighbours. The executor runs them
//                      only inside the region's screen bounds grown by the effect's footprint.
//   INSTANCE/composite kind masked, fragment: the effect's result drawn inside the region
//                      (scissored to its bounds, and stencil-tested against the mask's value)
//                      over the previous chain value. In place where that is safe: the
//                      composite modifies the previous value (a new version of it, docs/masks.md,
//                      "In place") and reads only the effect's result. Otherwise it writes
//                      INSTANCE/masked, a compute copy of the previous value with the draw on top.
// ExpandedChain::regions records which passes each region bounds (region_bounds.h).
#pragma once

#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/effect/chain.h"
#include "engine/effect/program.h"

namespace fx::effect {

inline constexpr const char* kMaskPass = "masks";
inline constexpr const char* kMaskStencil = "masks/stencil";
inline constexpr int kMaxStencilMasks = 255;  // 8 stencil bits; 0 means no mask

// Samplers of the composite program: the previous value (not in place) and the effect's result.
inline constexpr const char* kMaskedPrevious = "fx_masked_previous";
inline constexpr const char* kMaskedResult = "fx_masked_result";
// The composite's int uniform: 0 draws the previous value, 1 the effect's result.
inline constexpr const char* kMaskedInside = "fx_masked_inside";

// Ok, or an error at the entry's "mask" value: no masks at all, or none of this name (with a
// suggestion). `masks` are the scene's and the chain's.
[[nodiscard]] Status checkMaskName(const ChainEntry& entry, const std::vector<std::string>& masks);

// For a masked or area entry whose effect's programs are out.programs[firstProgram...]: adds the
// mask pass (once) and the composite, records the region (and marks the programs it confines)
// and returns the composite's result. `previous` is the chain value before the entry, `result`
// the effect's. `last`: no entry follows, so the composite may become the writer of `output`
// (never in place then).
[[nodiscard]] Result<std::string> addRegionComposite(
    ExpandedChain& out, const ChainEntry& entry, const EffectDesc& effect,
    const std::string& instance, size_t firstProgram, const std::string& previous,
    const std::string& result, graph::Format format, bool last);

// Whether a composite in `format` may modify `previous` in place (docs/masks.md, "In place"):
// a chain intermediate (not imported, not history) of the viewport's size, in that format.
[[nodiscard]] bool compositeInPlace(const graph::Graph& g, const std::string& previous,
                                    graph::Format format);

}  // namespace fx::effect
