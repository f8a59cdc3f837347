// Compiling and linking GLSL. The info log is returned as an error value; mapping it back to
// the user's file and line is the effect loader's job (#line directives).
#pragma once

#include <string>

#include "engine/core/error.h"

namespace fx::gl {

// A program object name; 0 is "none".
using ProgramId = unsigned int;

struct ShaderStage {
  unsigned int type = 0;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
  std::string source;
  std::string name;  // for messages, e.g. the effect pass
};

// On failure `rawLog`, when given, receives the driver's info log alone (for mapping it back to
// user files); the error message has a header naming the stage and shader.
[[nodiscard]] Result<ProgramId> buildProgram(const ShaderStage* stages, int count,
                                             std::string* rawLog = nullptr);

inline Result<ProgramId> buildProgram(const ShaderStage& vertex, const ShaderStage& fragment) {
  const ShaderStage stages[] = {vertex, fragment};
  return buildProgram(stages, 2);
}

inline Result<ProgramId> buildProgram(const ShaderStage& compute) {
  return buildProgram(&compute, 1);
}

// The vertex shader of a full-screen triangle drawn with no vertex buffer (gl_VertexID 0..2).
[[nodiscard]] const char* fullscreenTriangleVertexSource();

}  // namespace fx::gl
