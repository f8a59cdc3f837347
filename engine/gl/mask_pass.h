// The plan's `mask` passes and `masked` composites (engine/effect/chain_mask.h). A mask pass
// draws a scene mask's world-space triangles into its stencil texture (DEPTH24_STENCIL8, depth
// unused) with stencil value kMaskStencilValue, discarding fragments behind scene.depth so that
// a hidden part of an opening stays hidden. The composite then draws twice into a framebuffer
// of its output plus that stencil: the previous chain value everywhere, then the effect's result
// where the stencil matches.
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

  // Clears the stencil of `fbo` and rasterises `xyz` (world space, 3 floats a vertex) with
  // `viewProj`, depth-tested against the scene depth texture `depth`.
  void draw(uint32_t fbo, int width, int height, const std::vector<float>& xyz,
            const float* viewProj, uint32_t depth);

 private:
  uint32_t program_ = 0, vao_ = 0, vbo_ = 0;
  size_t vboBytes_ = 0;
  int locViewProj_ = -1;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> fbos_;  // (color, stencil) -> FBO
};

}  // namespace fx::gl
