// Reference of fx_gradient_noise (effects/common/noise.glsl) in double precision, from the same
// hash (tests/reference/noise.h): Perlin's improved noise (SIGGRAPH 2002) with gradients chosen
// by pcg3d of the lattice point.
#pragma once

#include <cmath>
#include <cstdint>

#include "tests/reference/noise.h"

namespace fx::ref {

inline double gradientDot(int cx, int cy, int cz, double fx, double fy, double fz) {
  const uint32_t h = pcg3d({uint32_t(cx), uint32_t(cy), uint32_t(cz)})[0] & 15u;
  const double u = h < 8u ? fx : fy;
  const double v = h < 4u ? fy : (h == 12u || h == 14u ? fx : fz);
  return ((h & 1u) == 0u ? u : -u) + ((h & 2u) == 0u ? v : -v);
}

inline double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

inline double lerp(double a, double b, double t) { return a + (b - a) * t; }

inline double gradientNoise(double x, double y, double z) {
  const double ix = std::floor(x), iy = std::floor(y), iz = std::floor(z);
  const double fx = x - ix, fy = y - iy, fz = z - iz;
  const int cx = int(ix), cy = int(iy), cz = int(iz);
  const double wx = fade(fx), wy = fade(fy), wz = fade(fz);
  double n[2][2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c)
        n[a][b][c] = gradientDot(cx + a, cy + b, cz + c, fx - a, fy - b, fz - c);
  const double x00 = lerp(n[0][0][0], n[1][0][0], wx), x10 = lerp(n[0][1][0], n[1][1][0], wx);
  const double x01 = lerp(n[0][0][1], n[1][0][1], wx), x11 = lerp(n[0][1][1], n[1][1][1], wx);
  return lerp(lerp(x00, x10, wy), lerp(x01, x11, wy), wz);
}

}  // namespace fx::ref
