// The plan's mask pass and masked composites (engine/effect/chain_mask.h). The mask pass draws
// every mask's world-space triangles into one DEPTH24_STENCIL8 texture, mask i with stencil
// value i + 1. Fragments behind scene.depth are discarded, so a hidden part of an opening stays
// hidden; the texture's own depth keeps the nearest mask where two overlap on screen. A
// composite then draws into a framebuffer of its output plus that stencil.
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "engine/core/error.h"

namespace fx::gl {

class MaskRasterizer {
 public:
  MaskRasterizer() = default;
  ~MaskRasterizer();
  MaskRasterizer(const MaskRasterizer&) = delete;
  MaskRasterizer& operator=(const MaskRasterizer&) = delete;

  // Compiles the program once; needs a current GL context.
  [[nodiscard]] Status init();
  // Forgets the framebuffers of the previous plan (texture names may be reused).
  void beginPlan();
  // A framebuffer with `color` (0: none) and `stencil` as its depth-stencil attachment.
  [[nodiscard]] uint32_t framebuffer(uint32_t color, uint32_t colorAttachment, uint32_t stencil);

  // Clears the stencil (to 0) and the depth (to the far plane) of `fbo`.
  void clear(uint32_t fbo);
  // Rasterises `xyz` (world space, 3 floats a vertex) with `viewProj` into the stencil of `fbo`
  // as `value`, depth-tested against the scene depth texture `sceneDepth`.
  void draw(uint32_t fbo, int width, int height, const std::vector<float>& xyz,
            const float* viewProj, uint32_t sceneDepth, int value);

 private:
  uint32_t program_ = 0, vao_ = 0, vbo_ = 0;
  size_t vboBytes_ = 0;
  int locViewProj_ = -1;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> fbos_;  // (color, stencil) -> FBO
};

}  // namespace fx::gl
