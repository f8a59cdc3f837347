#include "engine/gl/scene/scene_framebuffer.h"
#include "engine/core/error_ids.h"

#include <glad/gl.h>

#include <cstdio>
#include <string>

namespace fx::gl {
namespace {

std::string hex(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", v);
  return buf;
}

}  // namespace

SceneFramebuffer::~SceneFramebuffer() {
  release();
  glDeleteTextures(1, &depthStencil_);
}

void SceneFramebuffer::release() {
  glDeleteFramebuffers(1, &fbo_);
  fbo_ = 0;
  targets_ = {};
  attachments_ = {};
}

Status SceneFramebuffer::use(const SceneTargets& t) {
  if (fbo_ && t == targets_) return Ok{};
  release();
  if (!t.color || t.width <= 0 || t.height <= 0)
    return makeError(ErrorId::gpu_framebuffer_incomplete, {},
                     "the scene pass has no scene.color target");
  glCreateFramebuffers(1, &fbo_);
  GLenum draw[3] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE};
  int n = 1;
  glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, t.color, 0);
  for (uint32_t tex : {t.velocity, t.normal}) {
    if (!tex) continue;
    draw[n] = GLenum(GL_COLOR_ATTACHMENT0 + n);
    glNamedFramebufferTexture(fbo_, draw[n++], tex, 0);
  }
  glNamedFramebufferDrawBuffers(fbo_, n, draw);
  attachments_.colorAttachments = n;
  attachments_.velocity = t.velocity != 0;
  attachments_.normal = t.normal != 0;
  if (t.depth) {
    glNamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, t.depth, 0);
    attachments_.sceneDepth = true;
    // The private buffer is not needed while the plan's depth is attached.
    glDeleteTextures(1, &depthStencil_);
    depthStencil_ = 0;
  } else {
    if (!depthStencil_ || depthStencilWidth_ != t.width || depthStencilHeight_ != t.height) {
      glDeleteTextures(1, &depthStencil_);
      glCreateTextures(GL_TEXTURE_2D, 1, &depthStencil_);
      glTextureStorage2D(depthStencil_, 1, GL_DEPTH32F_STENCIL8, t.width, t.height);
      depthStencilWidth_ = t.width;
      depthStencilHeight_ = t.height;
    }
    glNamedFramebufferTexture(fbo_, GL_DEPTH_STENCIL_ATTACHMENT, depthStencil_, 0);
    attachments_.privateDepthStencil = true;
  }
  const GLenum status = glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    return makeError(ErrorId::gpu_framebuffer_incomplete, {},
                     "the scene framebuffer is incomplete (status " + hex(status) + ")");
  }
  targets_ = t;
  return Ok{};
}

void SceneFramebuffer::clear(const glm::vec4& background) const {
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(fbo_, GL_COLOR, 0, &background[0]);
  for (int i = 1; i < attachments_.colorAttachments; ++i)
    glClearNamedFramebufferfv(fbo_, GL_COLOR, i, zero);
  if (attachments_.sceneDepth) {
    const float one = 1.0f;
    glClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &one);
  } else {
    glClearNamedFramebufferfi(fbo_, GL_DEPTH_STENCIL, 0, 1.0f, 0);
  }
}

}  // namespace fx::gl
