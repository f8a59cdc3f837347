// Double-precision reference of effects/vignette (formulas in its effect.json description).
#pragma once

#include <algorithm>
#include <cmath>

namespace fx::ref {

struct VignetteParams {
  bool optical = false;
  double radius = 0.5, softness = 1.3, strength = 0.9;
  bool aspectCorrect = true;
};

// The distance from the centre of GL pixel (px, py) of a width x height target: 1 at the middle
// of the top and bottom edges.
inline double vignetteDistance(const VignetteParams& p, int px, int py, int width, int height) {
  double x = 2.0 * (px + 0.5) / width - 1.0, y = 2.0 * (py + 0.5) / height - 1.0;
  if (p.aspectCorrect) x *= double(width) / height;
  return std::sqrt(x * x + y * y);
}

inline double vignetteFactor(const VignetteParams& p, double d) {
  if (p.optical) {
    const double r2 = p.radius * p.radius, q = r2 + d * d;
    const double c2 = q > 0.0 ? r2 / q : 1.0;
    return c2 * c2;
  }
  const double t = p.softness > 0.0 ? std::clamp((d - p.radius) / p.softness, 0.0, 1.0)
                                    : (d > p.radius ? 1.0 : 0.0);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

// The multiplier of the colour: mix(1, v, strength).
inline double vignetteGain(const VignetteParams& p, double d) {
  return 1.0 - p.strength * (1.0 - vignetteFactor(p, d));
}

// |d gain / d d|, bounded, for the tolerance: smoothstep's slope is at most 1.5 / softness,
// cos^4's at most 1.5 / radius (4 r^4 d / (r^2 + d^2)^3 peaks at d = r / sqrt(5)).
inline double vignetteSlope(const VignetteParams& p) {
  const double s = p.optical ? p.radius : p.softness;
  return p.strength * 1.5 / std::max(s, 1e-30);
}

// The output channel for input value v (rgb; alpha is kept).
inline double vignetteApply(double gain, double v) { return gain > 0.0 ? v * gain : 0.0; }

}  // namespace fx::ref
