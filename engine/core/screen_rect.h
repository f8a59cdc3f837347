// Screen-space rectangles for masked and area passes, which run only inside their region's
// screen bounds grown by the effect's footprint (docs/masks.md, "Bounds"). Pixels follow GL's
// window convention: x right and y up from the bottom-left corner, as glScissor and an effect's
// `pixel` do. Plain math, no GL.
#pragma once

#include <cstddef>
#include <vector>

namespace fx {

// Pixels x0 <= x < x1, y0 <= y < y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  [[nodiscard]] bool empty() const { return x1 <= x0 || y1 <= y0; }
  [[nodiscard]] int width() const { return empty() ? 0 : x1 - x0; }
  [[nodiscard]] int height() const { return empty() ? 0 : y1 - y0; }
  bool operator==(const PixelRect& o) const {
    return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1;
  }
  bool operator!=(const PixelRect& o) const { return !(*this == o); }
};

[[nodiscard]] inline PixelRect fullRect(int width, int height) { return {0, 0, width, height}; }

// The pixels whose centres world-space triangles (x, y, z per vertex, 3 vertices a triangle)
// can cover under `viewProj` (column-major, GL clip space) in a width x height viewport.
// Triangles are clipped to the near plane first, so geometry behind the camera adds nothing;
// the result is clamped to the viewport and empty when nothing is visible.
[[nodiscard]] PixelRect screenBounds(const float* xyz, size_t vertexCount, const float* viewProj,
                                     int width, int height);

// `r` grown by `by` pixels on every side, clamped to the viewport; an empty `r` stays empty.
[[nodiscard]] PixelRect growRect(const PixelRect& r, int by, int width, int height);

// `r`, in a fromW x fromH viewport, mapped outward onto a toW x toH texture plus one texel on
// every side (bilinear reads of the next pass), clamped. Equal sizes map `r` unchanged.
[[nodiscard]] PixelRect scaleRect(const PixelRect& r, int fromW, int fromH, int toW, int toH);

// The 12 triangles of an axis-aligned box: `center` and edge lengths `size` (world units).
void boxTriangles(const float center[3], const float size[3], std::vector<float>* xyz);

}  // namespace fx
