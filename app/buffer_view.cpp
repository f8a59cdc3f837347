#include "app/buffer_view.h"

#include <glad/gl.h>

#include <cstdio>

#include "engine/gl/shader.h"
#include "engine/graph/graph.h"

namespace fx::viewer {
namespace {

// The depth mapping solves GL's projection for view z as effects/common/camera.glsl's
// fx_linear_depth does (perspective and orthographic cameras alike), so the picture shows the
// distances the effects see.
constexpr const char* kSource = R"(#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D src;
layout(binding = 0, rgba8) writeonly uniform image2D dst;
uniform int kind;
uniform mat4 proj;
uniform float nearPlane, farPlane, velocitySpan;

float linearDepth(float d) {
  float ndc = 2.0 * max(d, 0.0) - 1.0;
  float z = (ndc * proj[3][3] - proj[3][2]) / (ndc * proj[2][3] - proj[2][2]);
  return z < farPlane ? max(z, nearPlane) : farPlane;
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(dst)))) return;
  vec4 v = texelFetch(src, p, 0);
  vec3 c;
  if (kind == 1) {
    float t = log(linearDepth(v.r) / nearPlane) / log(farPlane / nearPlane);
    c = v.r < 1.0 ? vec3(t) : vec3(1.0);
  } else if (kind == 2) {
    c = v.w > 0.0 ? 0.5 + 0.5 * v.xyz : vec3(0.0);
  } else {
    c = vec3(0.5 + v.xy / velocitySpan, 0.5);
  }
  // NaN fails both comparisons: shown black rather than left to the driver.
  c = mix(vec3(0.0), clamp(c, 0.0, 1.0), greaterThanEqual(c, vec3(-1e30)));
  imageStore(dst, p, vec4(c, 1.0));
}
)";

}  // namespace

BufferKind bufferKind(const std::string& name, bool depthFormat) {
  if (name == graph::kSceneDepth || depthFormat) return BufferKind::depth;
  if (name == graph::kSceneNormal) return BufferKind::normal;
  if (name == graph::kSceneVelocity) return BufferKind::velocity;
  return BufferKind::color;
}

std::string bufferCaption(BufferKind kind, const gl::FrameInputs& camera) {
  char text[200] = "";
  switch (kind) {
    case BufferKind::color: break;
    case BufferKind::depth:
      std::snprintf(text, sizeof text,
                    "linear depth, log scale: near %.3g (black) to far %.3g (white), sky white",
                    double(camera.nearPlane), double(camera.farPlane));
      break;
    case BufferKind::normal:
      std::snprintf(text, sizeof text, "world-space normal as 0.5 + 0.5 n; black: nothing drawn");
      break;
    case BufferKind::velocity:
      std::snprintf(text, sizeof text, "velocity as 0.5 + v / %.0f px per frame (x red, y green)",
                    double(BufferView::kVelocitySpan));
      break;
  }
  return text;
}

BufferView::~BufferView() {
  if (program_) glDeleteProgram(program_);
  if (sampler_) glDeleteSamplers(1, &sampler_);
  if (display_) glDeleteTextures(1, &display_);
}

uint32_t BufferView::toDisplay(uint32_t texture, int width, int height, BufferKind kind,
                               const gl::FrameInputs& camera) {
  if (!texture || width <= 0 || height <= 0 || kind == BufferKind::color) return 0;
  if (!tried_) {
    tried_ = true;
    auto program = gl::buildProgram(gl::ShaderStage{GL_COMPUTE_SHADER, kSource, "buffer view"});
    if (!program) {
      error_ = program.errors().front().str();
      return 0;
    }
    program_ = program.value();
    // The resource's own filter may ask for mipmaps it does not have, which makes texelFetch
    // read zeros: a sampler of its own keeps the texture complete.
    glCreateSamplers(1, &sampler_);
    glSamplerParameteri(sampler_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(sampler_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  if (!program_) return 0;
  if (width != displayW_ || height != displayH_) {
    if (display_) glDeleteTextures(1, &display_);
    glCreateTextures(GL_TEXTURE_2D, 1, &display_);
    glTextureStorage2D(display_, 1, GL_RGBA8, width, height);
    displayW_ = width;
    displayH_ = height;
  }
  glUseProgram(program_);
  glProgramUniform1i(program_, glGetUniformLocation(program_, "kind"), int(kind));
  glProgramUniformMatrix4fv(program_, glGetUniformLocation(program_, "proj"), 1, GL_FALSE,
                            camera.proj);
  glProgramUniform1f(program_, glGetUniformLocation(program_, "nearPlane"), camera.nearPlane);
  glProgramUniform1f(program_, glGetUniformLocation(program_, "farPlane"), camera.farPlane);
  glProgramUniform1f(program_, glGetUniformLocation(program_, "velocitySpan"), kVelocitySpan);
  glBindTextureUnit(0, texture);
  glBindSampler(0, sampler_);
  glBindImageTexture(0, display_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
  glDispatchCompute(GLuint(width + 7) / 8, GLuint(height + 7) / 8, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  glBindSampler(0, 0);
  glUseProgram(0);
  return display_;
}

}  // namespace fx::viewer
