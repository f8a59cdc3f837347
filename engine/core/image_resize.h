// Resampling on the CPU, for inputs whose size differs from the render size.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/core/image.h"

namespace fx {

// Bilinear, sampling at texel centres with clamp-to-edge, as a GL linear sampler would.
[[nodiscard]] Image resizeBilinear(const Image& src, int width, int height);

// The same sampling from any source of texels: texel(x, y) returns a pointer to the 4 floats of
// source texel (x, y) of a srcWidth x srcHeight image, valid until the next call. The decoders
// use it to resample while they convert stored integers, so a large file never costs floats at
// its own size (docs/reliability.md, "Limits"); resizeBilinear is it over an Image.
template <class Texel>
Image resampleBilinear(int srcWidth, int srcHeight, int width, int height, Texel&& texel) {
  Image out;
  out.width = width;
  out.height = height;
  out.rgba.resize(size_t(width) * size_t(height) * 4);
  auto clampi = [](int v, int hi) { return std::min(std::max(v, 0), hi); };
  for (int y = 0; y < height; ++y) {
    const double sy = (y + 0.5) * srcHeight / height - 0.5;
    const int y0 = int(std::floor(sy));
    const double fy = sy - y0;
    const int ya = clampi(y0, srcHeight - 1), yb = clampi(y0 + 1, srcHeight - 1);
    for (int x = 0; x < width; ++x) {
      const double sx = (x + 0.5) * srcWidth / width - 0.5;
      const int x0 = int(std::floor(sx));
      const double fx = sx - x0;
      const int xa = clampi(x0, srcWidth - 1), xb = clampi(x0 + 1, srcWidth - 1);
      float p[4][4];
      const int at[4][2] = {{xa, ya}, {xb, ya}, {xa, yb}, {xb, yb}};
      for (int i = 0; i < 4; ++i) std::copy_n(texel(at[i][0], at[i][1]), 4, p[i]);
      float* o = out.pixel(x, y);
      for (int c = 0; c < 4; ++c)
        o[c] = float((p[0][c] * (1 - fx) + p[1][c] * fx) * (1 - fy) +
                     (p[2][c] * (1 - fx) + p[3][c] * fx) * fy);
    }
  }
  return out;
}

}  // namespace fx
