// Double-precision CPU reference of effects/frost. The noise lookup is anchored at GL texel
// (0, 0) and reads the noise texture in GL order, so the work happens in GL row order.
#pragma once

#include <cmath>

#include "tests/reference/blur.h"

namespace fx::ref {

struct FrostParams {
  double frequency = 2.0, amount = 2.0;
  int blur = 1;
};

// `noise` is assets/textures/noise.png loaded raw (image order, k / 255 as floats).
inline ImageD frost(const ImageD& input, const Image& noise, FrostParams p, bool fp16 = false) {
  const ImageD in = flipY(input);
  const int nw = noise.width, nh = noise.height;
  // The shader rounds each noise texel back to k / 255, undoing the rgba16f upload.
  auto noiseTexel = [&](int x, int y, int c) {
    x = ((x % nw) + nw) % nw;
    y = ((y % nh) + nh) % nh;
    return std::floor(double(noise.pixel(x, nh - 1 - y)[c]) * 255.0 + 0.5) / 255.0;
  };
  // frequency in 1/256ths; s = (p + 0.5) * F / 256 - 0.5 noise texels, exactly.
  const long f256 = long(std::floor(double(float(p.frequency)) * 256.0 + 0.5));
  const double amount = float(p.amount);
  ImageD distorted(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const long sx = (2L * x + 1) * f256 - 256, sy = (2L * y + 1) * f256 - 256;
      const int ix = int(std::floor(sx / 512.0)), iy = int(std::floor(sy / 512.0));
      const double tx = double(sx - 512L * ix) / 512.0, ty = double(sy - 512L * iy) / 512.0;
      double offset[2];
      for (int c = 0; c < 2; ++c) {
        const double n =
            (1 - ty) * ((1 - tx) * noiseTexel(ix, iy, c) + tx * noiseTexel(ix + 1, iy, c)) +
            ty * ((1 - tx) * noiseTexel(ix, iy + 1, c) + tx * noiseTexel(ix + 1, iy + 1, c));
        offset[c] = (n * 2.0 - 1.0) * amount;
      }
      const double bx = std::floor(offset[0]), by = std::floor(offset[1]);
      const double fx = offset[0] - bx, fy = offset[1] - by;
      const int x0 = x + int(bx), y0 = y + int(by);
      for (int c = 0; c < 4; ++c)
        distorted.at(x, y, c) =
            (1 - fy) * ((1 - fx) * in.clamped(x0, y0, c) + fx * in.clamped(x0 + 1, y0, c)) +
            fy * ((1 - fx) * in.clamped(x0, y0 + 1, c) + fx * in.clamped(x0 + 1, y0 + 1, c));
    }
  return flipY(boxMean(store(distorted, fp16), p.blur));
}

}  // namespace fx::ref
