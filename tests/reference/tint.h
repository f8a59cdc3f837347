// Double-precision reference of effects/tint_gradient.
#pragma once

#include "tests/reference/color.h"

namespace fx::ref {

struct TintParams {
  Rgb colorA = {1.0, 0.78, 0.6}, colorB = {0.6, 0.78, 1.0};
  double hueSpeed = 0.0, angle = 0.0, amount = 1.0;
};

inline Rgb advanceHue(Rgb c, double degrees) {
  for (double& v : c) v = std::clamp(v, 0.0, 1.0);
  Rgb hsl = rgbToHsl(c);
  hsl[0] = wrapHue(hsl[0] + degrees);
  return hslToRgb(hsl);
}

// The tint at GL pixel (px, py) (py = 0 is the BOTTOM row) of a width x height target at time
// `time` seconds.
inline Rgb tintAt(const TintParams& p, int px, int py, int width, int height, double time) {
  const double turn = wrapHue(p.hueSpeed * time);
  const Rgb a = advanceHue(p.colorA, turn), b = advanceHue(p.colorB, turn);
  const double u = (px + 0.5) / width, v = (py + 0.5) / height;
  const double r = p.angle * kPi / 180.0, dx = std::cos(r), dy = std::sin(r);
  const double t =
      std::clamp(0.5 + ((u - 0.5) * dx + (v - 0.5) * dy) / (std::abs(dx) + std::abs(dy)), 0.0, 1.0);
  Rgb out;
  for (size_t i = 0; i < 3; ++i) {
    const double tint = a[i] + (b[i] - a[i]) * t;
    out[i] = 1.0 + (tint - 1.0) * p.amount;  // the factor the scene is multiplied by
  }
  return out;
}

}  // namespace fx::ref
