#include "engine/gl/shader.h"
#include "engine/core/error_ids.h"

#include <glad/gl.h>

#include <vector>

namespace fx::gl {
namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  (isProgram ? glGetProgramiv : glGetShaderiv)(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(size_t(length > 0 ? length : 0), '\0');
  if (length > 0)
    (isProgram ? glGetProgramInfoLog : glGetShaderInfoLog)(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

const char* stageName(unsigned type) {
  switch (type) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_COMPUTE_SHADER: return "compute";
    default: return "shader";
  }
}

}  // namespace

Result<ProgramId> buildProgram(const ShaderStage* stages, int count, std::string* rawLog) {
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (int i = 0; i < count; ++i) {
    GLuint s = glCreateShader(stages[i].type);
    const char* src = stages[i].source.c_str();
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    shaders.push_back(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      const std::string log = infoLog(s, false);
      if (rawLog) *rawLog = log;
      std::string message = std::string(stageName(stages[i].type)) + " shader '" + stages[i].name +
                            "' failed to compile:\n" + log;
      cleanup();
      return makeError(ErrorId::glsl_compile, {}, message);
    }
  }
  GLuint program = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program, s);
  glLinkProgram(program);
  for (GLuint s : shaders) glDetachShader(program, s);
  cleanup();
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    if (rawLog) *rawLog = infoLog(program, true);
    std::string message = "program '" + (count ? stages[0].name : std::string()) +
                          "' failed to link:\n" + infoLog(program, true);
    glDeleteProgram(program);
    return makeError(ErrorId::glsl_link, {}, message);
  }
  return ProgramId(program);
}

const char* fullscreenTriangleVertexSource() {
  return R"(#version 450 core
out vec2 v_uv;
void main() {
  // Vertices (-1,-1), (3,-1), (-1,3): one triangle covering the viewport, no vertex buffer.
  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  v_uv = p * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";
}

}  // namespace fx::gl
