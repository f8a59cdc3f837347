#include "engine/core/image_resize.h"

#include <algorithm>
#include <cmath>

namespace fx {

Image resizeBilinear(const Image& src, int width, int height) {
  Image out;
  out.width = width;
  out.height = height;
  out.rgba.resize(size_t(width) * size_t(height) * 4);
  auto clampi = [](int v, int hi) { return std::min(std::max(v, 0), hi); };
  for (int y = 0; y < height; ++y) {
    const double sy = (y + 0.5) * src.height / height - 0.5;
    const int y0 = int(std::floor(sy));
    const double fy = sy - y0;
    for (int x = 0; x < width; ++x) {
      const double sx = (x + 0.5) * src.width / width - 0.5;
      const int x0 = int(std::floor(sx));
      const double fx = sx - x0;
      const float* p00 = src.pixel(clampi(x0, src.width - 1), clampi(y0, src.height - 1));
      const float* p10 = src.pixel(clampi(x0 + 1, src.width - 1), clampi(y0, src.height - 1));
      const float* p01 = src.pixel(clampi(x0, src.width - 1), clampi(y0 + 1, src.height - 1));
      const float* p11 = src.pixel(clampi(x0 + 1, src.width - 1), clampi(y0 + 1, src.height - 1));
      float* o = out.pixel(x, y);
      for (int c = 0; c < 4; ++c)
        o[c] = float((p00[c] * (1 - fx) + p10[c] * fx) * (1 - fy) +
                     (p01[c] * (1 - fx) + p11[c] * fx) * fy);
    }
  }
  return out;
}

}  // namespace fx
