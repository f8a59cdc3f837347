#include "engine/gl/mask_pass.h"

#include <glad/gl.h>

#include "engine/gl/shader.h"

namespace fx::gl {
namespace {

const char* kVertex =
    "#version 450 core\n"
    "layout(location = 0) in vec3 fx_position;\n"
    "uniform mat4 fx_view_proj;\n"
    "void main() { gl_Position = fx_view_proj * vec4(fx_position, 1.0); }\n";

// The scene pass depth-tests with LESS; a mask fragment farther than the scene is hidden.
const char* kFragment =
    "#version 450 core\n"
    "layout(binding = 0) uniform sampler2D fx_scene_depth;\n"
    "void main() {\n"
    "  float d = texelFetch(fx_scene_depth, ivec2(gl_FragCoord.xy), 0).r;\n"
    "  if (gl_FragCoord.z > d) discard;\n"
    "}\n";

}  // namespace

MaskRasterizer::~MaskRasterizer() {
  beginPlan();
  if (program_) glDeleteProgram(program_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

Status MaskRasterizer::init() {
  if (program_) return Ok{};
  auto prog = buildProgram({GL_VERTEX_SHADER, kVertex, "mask pass"},
                           {GL_FRAGMENT_SHADER, kFragment, "mask pass"});
  if (!prog) return prog.errors();
  program_ = prog.value();
  locViewProj_ = glGetUniformLocation(program_, "fx_view_proj");
  glCreateVertexArrays(1, &vao_);
  glCreateBuffers(1, &vbo_);
  glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, 3 * sizeof(float));
  glEnableVertexArrayAttrib(vao_, 0);
  glVertexArrayAttribFormat(vao_, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao_, 0, 0);
  return Ok{};
}

void MaskRasterizer::beginPlan() {
  for (auto& [key, fbo] : fbos_) glDeleteFramebuffers(1, &fbo);
  fbos_.clear();
}

uint32_t MaskRasterizer::framebuffer(uint32_t color, uint32_t colorAttachment, uint32_t stencil) {
  if (auto it = fbos_.find({color, stencil}); it != fbos_.end()) return it->second;
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  if (color) {
    glNamedFramebufferTexture(fbo, colorAttachment, color, 0);
  } else {
    glNamedFramebufferDrawBuffer(fbo, GL_NONE);
    glNamedFramebufferReadBuffer(fbo, GL_NONE);
  }
  glNamedFramebufferTexture(fbo, GL_DEPTH_STENCIL_ATTACHMENT, stencil, 0);
  fbos_[{color, stencil}] = fbo;
  return fbo;
}

void MaskRasterizer::clear(uint32_t fbo) {
  glClearNamedFramebufferfi(fbo, GL_DEPTH_STENCIL, 0, 1.0f, 0);
}

void MaskRasterizer::draw(uint32_t fbo, int width, int height, const std::vector<float>& xyz,
                          const float* viewProj, uint32_t sceneDepth, int value) {
  if (xyz.empty()) return;
  const size_t bytes = xyz.size() * sizeof(float);
  if (bytes > vboBytes_) {
    glNamedBufferData(vbo_, GLsizeiptr(bytes), xyz.data(), GL_DYNAMIC_DRAW);
    vboBytes_ = bytes;
  } else {
    glNamedBufferSubData(vbo_, 0, GLsizeiptr(bytes), xyz.data());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, width, height);
  glUseProgram(program_);
  glProgramUniformMatrix4fv(program_, locViewProj_, 1, GL_FALSE, viewProj);
  glBindTextureUnit(0, sceneDepth);
  glBindSampler(0, 0);
  glBindVertexArray(vao_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glStencilFunc(GL_ALWAYS, value, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(xyz.size() / 3));
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace fx::gl
