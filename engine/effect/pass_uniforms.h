// The uniforms a pass gets from its effect instance: one per parameter (file parameters become
// textures instead), the enum constants, and the uniforms computed on the CPU (Gaussian
// kernels). Separate from expansion so a parameter edit can refresh uniforms alone.
#pragma once

#include "engine/effect/chain.h"
#include "engine/effect/program.h"

namespace fx::effect {

// The entry's override of `param`, or its default.
[[nodiscard]] ParamValue paramValueOf(const ChainEntry& entry, const ParamDesc& param);

// Appends the parameter and computed uniforms and the enum constants of `effect` to `program`.
void addParamUniforms(const EffectDesc& effect, const ChainEntry& entry, PassProgram& program);

}  // namespace fx::effect
