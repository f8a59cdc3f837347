// The scene pass's framebuffer: exactly the attachments the plan renders. Colour 0 is
// scene.color; scene.velocity and scene.normal follow only when rendered (in that order, the
// locations of SceneShaderOptions). Depth is scene.depth (DEPTH_COMPONENT32F) when a pass reads
// it, else a private DEPTH32F_STENCIL8 texture: rendering needs depth either way, and its
// stencil is where the mask pass can rasterise masks against the scene's depth.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "engine/gl/scene_pass.h"

namespace fx::gl {

struct SceneAttachments {
  int colorAttachments = 0;  // scene.color + velocity + normal actually attached
  bool velocity = false, normal = false;
  bool sceneDepth = false;  // depth is the plan's scene.depth texture
  bool privateDepthStencil = false;
};

class SceneFramebuffer {
 public:
  SceneFramebuffer() = default;
  SceneFramebuffer(const SceneFramebuffer&) = delete;
  SceneFramebuffer& operator=(const SceneFramebuffer&) = delete;
  ~SceneFramebuffer();

  // Rebuilds only when the targets changed. Errors: an incomplete framebuffer.
  [[nodiscard]] Status use(const SceneTargets& targets);
  // Colour to `background`, velocity and normal to 0, depth to 1, stencil to 0.
  void clear(const glm::vec4& background) const;

  [[nodiscard]] uint32_t id() const { return fbo_; }
  // The private depth-stencil texture; 0 while scene.depth is the depth attachment.
  [[nodiscard]] uint32_t privateDepthStencil() const { return depthStencil_; }
  [[nodiscard]] const SceneAttachments& attachments() const { return attachments_; }

 private:
  void release();

  SceneTargets targets_;
  uint32_t fbo_ = 0, depthStencil_ = 0;
  int depthStencilWidth_ = 0, depthStencilHeight_ = 0;
  SceneAttachments attachments_;
};

}  // namespace fx::gl
