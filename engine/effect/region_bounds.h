// Screen bounds of masked and area entries (chain_mask.h), for one camera: the executor computes
// them every frame, `fxgraph plan` once for the plan it prints. Plain math, no GL.
//
// A region's rectangle is the screen bounds of its geometry: a mask's triangles (clipped to the
// near plane; occlusion is ignored, so the bounds are conservative) or an area's world-space box.
// The effect's passes run inside that rectangle grown by the effect's footprint (mapped onto
// each pass's own resolution); the composite inside the rectangle itself.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/core/screen_rect.h"
#include "engine/effect/program.h"
#include "engine/graph/plan.h"

namespace fx::effect {

// The world-space triangles of a scene mask in this frame (x, y, z a vertex, 3 a triangle).
using SceneMaskTriangles = std::function<void(const std::string& mask, std::vector<float>* xyz)>;

// This frame's regions, for one camera: the triangles of every mask the stencil holds into
// `stencilXyz` (in `stencilMasks` order, ExpandedChain::stencilMasks: the mask with stencil
// value v at index v - 1; a chain mask's own triangles, else the scene's), and the viewport
// rectangle of every region into `rects` (in `regions` order: a mask's from those triangles, an
// area's from its box in `scratch`). The mask pass draws the same triangles, so a frame
// evaluates each mask once. Vectors are reused.
void evaluateRegions(const std::vector<ExpandedChain::Region>& regions,
                     const std::vector<std::string>& stencilMasks,
                     const std::vector<ChainMask>& chainMasks, const SceneMaskTriangles& scene,
                     const float* viewProj, int width, int height,
                     std::vector<std::vector<float>>* stencilXyz, std::vector<PixelRect>* rects,
                     std::vector<float>* scratch);

// Where a pass of a region writes, on its output of texW x texH: the region's rectangle, grown
// by `footprint` (< 0: unbounded, the whole output) unless the pass is the composite.
[[nodiscard]] PixelRect passRect(const PixelRect& region, int footprint, bool composite,
                                 int viewportW, int viewportH, int texW, int texH);

// Sets PlanPass::bounds of every region's passes.
void annotateBounds(graph::Plan& plan, const ExpandedChain& chain,
                    const std::vector<PixelRect>& rects);

}  // namespace fx::effect
