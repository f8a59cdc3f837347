// Double-precision reference of effects/film_grain (model in its effect.json description), on
// the same hash bits as the GPU (tests/reference/noise.h).
#pragma once

#include <algorithm>
#include <cmath>

#include "tests/reference/color.h"
#include "tests/reference/noise.h"

namespace fx::ref {

struct GrainParams {
  double amount = 0.1, size = 1.5;
  bool display = false;
  int seed = 0;
};

inline double grainValue(int kx, int ky, int frame, int seed) {
  const auto u = whiteNoise(kx, ky, frame, uint32_t(seed));
  return (u[0] + u[1] + u[2] + u[3] - 2.0) * std::sqrt(3.0);
}

// The unit-variance grain at GL pixel (px, py) of `frame`.
inline double grainAt(const GrainParams& p, int px, int py, int frame) {
  const auto shift = whiteNoise(0, 0, frame, uint32_t(p.seed) + 65536u);
  const double qx = (px + 0.5) / p.size + shift[0], qy = (py + 0.5) / p.size + shift[1];
  const double cx = std::floor(qx), cy = std::floor(qy);
  const double fx = qx - cx, fy = qy - cy;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const int kx = int(cx), ky = int(cy);
  const double w[4] = {(1 - sx) * (1 - sy), sx * (1 - sy), (1 - sx) * sy, sx * sy};
  const double n[4] = {grainValue(kx, ky, frame, p.seed), grainValue(kx + 1, ky, frame, p.seed),
                       grainValue(kx, ky + 1, frame, p.seed),
                       grainValue(kx + 1, ky + 1, frame, p.seed)};
  double sum = 0, norm = 0;
  for (int i = 0; i < 4; ++i) sum += w[i] * n[i], norm += w[i] * w[i];
  return sum / std::sqrt(norm);
}

// The grain's scale at colour c: the output is c * (1 + scale * g) (linear) or c + scale * g
// (display); 0 where the pixel is left as it is.
inline double grainScale(const GrainParams& p, const Rgb& c) {
  if (p.display) {
    const double l = luminance(c);  // the same weights, on encoded values
    if (!std::isfinite(l)) return 0.0;
    const double lc = std::clamp(l, 0.0, 1.0);
    return p.amount * 2.0 * std::sqrt(lc * (1.0 - lc));
  }
  const double y = luminance(c);
  if (!(y >= 1.17549435e-38) || !std::isfinite(y))
    return 0.0;  // as the shader: denormal Y is black
  return p.amount * std::sqrt(0.18 / y);
}

inline Rgb filmGrain(const GrainParams& p, const Rgb& c, double g) {
  const double s = grainScale(p, c);
  Rgb out = c;
  if (s == 0.0) return out;
  for (double& v : out) v = p.display ? v + s * g : v * std::max(0.0, 1.0 + s * g);
  return out;
}

}  // namespace fx::ref
