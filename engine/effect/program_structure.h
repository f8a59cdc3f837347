// Whether two expansions of a chain differ only in parameter values: then a running plan can
// keep its textures, programs and bindings and just take the new uniform values, footprints and
// region geometry (gl::Executor::updateUniforms). Anything else (a pass more or less, a new source,
// a define, a computed array of another length, another texture) needs a new prepare. Plain data,
// no GL.
#pragma once

#include <string>

#include "engine/effect/program.h"

namespace fx::effect {

// Same graph (passes, resources, outputs), same programs apart from uniform values (names,
// types and array lengths equal), same textures and files, same masked and area entries apart
// from their footprints, areas and chain masks' geometry. Conservative: false when unsure.
// It compares structureKey()s: one string of every field a prepare builds from, values left out.
[[nodiscard]] bool sameStructure(const ExpandedChain& a, const ExpandedChain& b);
[[nodiscard]] std::string structureKey(const ExpandedChain& chain);

}  // namespace fx::effect
