// Double-precision reference of effects/chromatic_aberration (model in its effect.json
// description).
#pragma once

#include <algorithm>
#include <cmath>

#include "tests/reference/blur.h"
#include "tests/reference/color.h"

namespace fx::ref {

struct AberrationParams {
  double amount = 0.006;
  int samples = 8;
  double distortion = 0.0;
  double centerX = 0.5, centerY = 0.5;
};

inline double aberrationPosition(int i, int n) { return 2.0 * (i + 0.5) / n - 1.0; }

inline Rgb aberrationResponse(double t) {
  const double mu[3] = {0.6, 0.0, -0.6};
  Rgb w;
  for (size_t c = 0; c < 3; ++c) {
    const double d = (t - mu[c]) / 0.35;
    w[c] = std::exp(-d * d);
  }
  return w;
}

// Texel (x, y) of `in` (GL rows: y = 0 is the bottom) with clamp-to-edge, sanitised.
inline double aberrationTexel(const ImageD& in, int x, int y, int c) {
  x = std::clamp(x, 0, in.width - 1);
  y = std::clamp(y, 0, in.height - 1);
  return sanitize(in.at(x, in.height - 1 - y, c), 0.0);
}

inline double aberrationRead(const ImageD& in, double px, double py, int c) {
  const double bx = px - 0.5, by = py - 0.5, x0 = std::floor(bx), y0 = std::floor(by);
  const double fx = bx - x0, fy = by - y0;
  const int i = int(x0), j = int(y0);
  const double lo = aberrationTexel(in, i, j, c) * (1 - fx) + aberrationTexel(in, i + 1, j, c) * fx;
  const double hi =
      aberrationTexel(in, i, j + 1, c) * (1 - fx) + aberrationTexel(in, i + 1, j + 1, c) * fx;
  return lo * (1 - fy) + hi * fy;
}

// The output rgb at GL pixel (px, py) (py = 0 is the bottom row).
inline Rgb chromaticAberration(const AberrationParams& p, const ImageD& in, int px, int py) {
  const double w = in.width, h = in.height;
  const double cx = p.centerX * w, cy = p.centerY * h, d = 0.5 * std::sqrt(w * w + h * h);
  double rx = px + 0.5 - cx, ry = py + 0.5 - cy;
  const double k = 1.0 + p.distortion * (rx * rx + ry * ry) / (d * d);
  rx *= k;
  ry *= k;
  Rgb total = {0, 0, 0}, sum = {0, 0, 0};
  for (int i = 0; i < p.samples; ++i) {
    const Rgb r = aberrationResponse(aberrationPosition(i, p.samples));
    for (size_t c = 0; c < 3; ++c) total[c] += r[c];
  }
  for (int i = 0; i < p.samples; ++i) {
    const double t = aberrationPosition(i, p.samples), s = 1.0 + t * p.amount;
    const Rgb r = aberrationResponse(t);
    for (size_t c = 0; c < 3; ++c)
      sum[c] += r[c] / total[c] * aberrationRead(in, cx + rx * s, cy + ry * s, int(c));
  }
  return sum;
}

}  // namespace fx::ref
