// The GL smoke test: a real headless context renders a full-screen pass into an RGBA16F texture
// and the values read back are the ones the shader wrote.
#include <glad/gl.h>

#include <string>
#include <vector>

#include "engine/core/log.h"
#include "engine/gl/shader.h"
#include "tests/gl/gl_test_context.h"

namespace {

constexpr int kW = 64, kH = 32;

// Texel centres (x + 0.5) / 64 are multiples of 2^-7, exact in fp16, so equality is exact.
float expectedR(int x) { return (float(x) + 0.5f) / float(kW); }
float expectedG(int y) { return (float(y) + 0.5f) / float(kH); }

GLuint makeTexture() {
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, 1, GL_RGBA16F, kW, kH);
  return tex;
}

std::vector<float> readBack(GLuint tex) {
  std::vector<float> px(size_t(kW) * kH * 4, -1.0f);
  glGetTextureImage(tex, 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * sizeof(float)), px.data());
  return px;
}

void checkPattern(const std::vector<float>& px) {
  int bad = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float* p = &px[(size_t(y) * kW + x) * 4];
      if (p[0] != expectedR(x) || p[1] != expectedG(y) || p[2] != -2.5f || p[3] != 1024.0f) ++bad;
    }
  CHECK(bad == 0);
}

}  // namespace

TEST_CASE("headless EGL gives a GL 4.5 core context") {
  const fx::gl::ContextInfo& info = fx::test::glContext().info();
  MESSAGE("GL_RENDERER = " << info.renderer << ", GL_VERSION = " << info.version << " via "
                           << info.platform);
  CHECK(info.major * 10 + info.minor >= 45);
  CHECK(!info.renderer.empty());
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  CHECK((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
}

TEST_CASE("a full-screen fragment pass renders into RGBA16F") {
  fx::test::glContext();
  const char* fs = R"(#version 450 core
in vec2 v_uv;
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(v_uv, -2.5, 1024.0); }
)";
  auto program = fx::gl::buildProgram(
      {GL_VERTEX_SHADER, fx::gl::fullscreenTriangleVertexSource(), "fs-triangle"},
      {GL_FRAGMENT_SHADER, fs, "smoke"});
  REQUIRE_MESSAGE(program.ok(), fx::errorText(program));

  GLuint tex = makeTexture(), fbo = 0, vao = 0;
  glCreateFramebuffers(1, &fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, tex, 0);
  REQUIRE(glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
  glCreateVertexArrays(1, &vao);

  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, kW, kH);
  glUseProgram(program.value());
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  CHECK(glGetError() == GL_NO_ERROR);

  checkPattern(readBack(tex));

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteTextures(1, &tex);
  glDeleteProgram(program.value());
}

TEST_CASE("the same pattern as a compute dispatch with imageStore") {
  fx::test::glContext();
  const char* cs = R"(#version 450 core
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f, binding = 0) uniform writeonly image2D u_out;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(u_out);
  if (any(greaterThanEqual(p, size))) return;
  imageStore(u_out, p, vec4((vec2(p) + 0.5) / vec2(size), -2.5, 1024.0));
}
)";
  auto program = fx::gl::buildProgram({GL_COMPUTE_SHADER, cs, "smoke-compute"});
  REQUIRE_MESSAGE(program.ok(), fx::errorText(program));
  GLuint tex = makeTexture();
  glUseProgram(program.value());
  glBindImageTexture(0, tex, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  glDispatchCompute((kW + 7) / 8, (kH + 7) / 8, 1);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  checkPattern(readBack(tex));
  glDeleteTextures(1, &tex);
  glDeleteProgram(program.value());
}

TEST_CASE("GL errors reach fx::log through KHR_debug") {
  REQUIRE(fx::test::glContext().info().debugOutput);
  std::vector<std::string> errors;
  auto previous = fx::setLogSink([&](fx::LogLevel level, std::string_view msg) {
    if (level == fx::LogLevel::error) errors.emplace_back(msg);
  });
  glEnable(0x7FFF);  // not a capability: GL_INVALID_ENUM
  fx::setLogSink(previous);
  CHECK(glGetError() == GL_INVALID_ENUM);
  REQUIRE(errors.size() >= 1);
  CHECK(errors[0].find("GL api") != std::string::npos);
}

TEST_CASE("a GLSL error comes back as an error value with the compiler's log") {
  fx::test::glContext();
  auto program = fx::gl::buildProgram(
      {GL_COMPUTE_SHADER, "#version 450 core\nlayout(local_size_x=1) in;\nvoid main() { nope; }\n",
       "broken"});
  REQUIRE_FALSE(program.ok());
  CHECK(program.error().message.find("compute shader 'broken' failed to compile") == 0);
  CHECK(program.error().message.find("nope") != std::string::npos);
}
