// One effect source, two ways to run it. An effect pass defines
//     vec4 effect(vec2 uv, ivec2 pixel)
// and the engine wraps it either as a fragment shader (a full-screen triangle, stencil-testable)
// or as a compute shader that imageStores into the output. Both see the same prelude: built-in
// uniforms, parameters, samplers and helpers (docs/effect-format.md, "Shader interface").
#pragma once

#include <string>

#include "engine/effect/program.h"

namespace fx::effect {

// The image format qualifier for imageStore, or "" when the format cannot be stored
// (srgb8_alpha8): such passes run as fragment passes.
[[nodiscard]] const char* imageFormatQualifier(graph::Format f);

// Which mode a pass runs in (compute or fragment, never auto_): fragment when forced, asked for
// or unstorable, else compute. `reason` explains a fragment choice for the plan. Chain expansion
// calls it once per pass (annotateModes); the executor runs the plan's choice.
[[nodiscard]] PassMode chooseMode(const PassProgram& program, PassMode force, std::string* reason);

// The complete GLSL for `program` in `mode`. Errors in it map back through program.source.files.
[[nodiscard]] std::string wrapShader(const PassProgram& program, PassMode mode);

}  // namespace fx::effect
