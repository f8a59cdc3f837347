// Double-precision references for effects/common/color.glsl: the same formulas, so effect
// references can compose them. The sRGB transfer functions are engine/core/srgb.h's.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/core/srgb.h"

namespace fx::ref {

using Rgb = std::array<double, 3>;

inline constexpr double kHalfMax = 65504.0;  // the largest finite fp16 value
inline constexpr double kPi = 3.14159265358979323846;

inline double luminance(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

// fx_sanitize: non-finite -> fallback, finite clamped to +-kHalfMax.
inline double sanitize(double v, double fallback) {
  return std::isfinite(v) ? std::clamp(v, -kHalfMax, kHalfMax) : fallback;
}

inline double wrapHue(double h) {
  h -= 360.0 * std::floor(h / 360.0);
  return h >= 360.0 ? h - 360.0 : h;
}

// CSS Color 4 rgbToHsl; grey -> hue 0, saturation 0.
inline Rgb rgbToHsl(const Rgb& c) {
  const double hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  const double l = 0.5 * (hi + lo), d = hi - lo;
  if (!(d > 0.0)) return {0.0, 0.0, l};
  const double s = std::clamp(d / std::max(1.0 - std::abs(hi + lo - 1.0), d), 0.0, 1.0);
  double h;
  if (hi == c[0])
    h = (c[1] - c[2]) / d + (c[1] < c[2] ? 6.0 : 0.0);
  else if (hi == c[1])
    h = (c[2] - c[0]) / d + 2.0;
  else
    h = (c[0] - c[1]) / d + 4.0;
  return {wrapHue(h * 60.0), s, l};
}

// CSS Color 4 hslToRgb.
inline Rgb hslToRgb(const Rgb& hsl) {
  const double h = wrapHue(hsl[0]), a = hsl[1] * std::min(hsl[2], 1.0 - hsl[2]);
  Rgb out;
  const double n[3] = {0.0, 8.0, 4.0};
  for (int i = 0; i < 3; ++i) {
    const double k = std::fmod(n[i] + h / 30.0, 12.0);
    out[size_t(i)] = hsl[2] - a * std::clamp(std::min(k - 3.0, 9.0 - k), -1.0, 1.0);
  }
  return out;
}

// Rotation about the grey axis by `degrees` (Rodrigues).
inline Rgb hueRotate(const Rgb& c, double degrees) {
  const double a = degrees * kPi / 180.0, cs = std::cos(a), sn = std::sin(a);
  const double k = 1.0 / std::sqrt(3.0);
  const double dot = k * (c[0] + c[1] + c[2]);
  const Rgb cross = {k * (c[2] - c[1]), k * (c[0] - c[2]), k * (c[1] - c[0])};  // u x c
  Rgb out;
  for (size_t i = 0; i < 3; ++i) out[i] = c[i] * cs + cross[i] * sn + k * dot * (1.0 - cs);
  return out;
}

inline Rgb srgbEncode(const Rgb& c) {
  return {linearToSrgb(c[0]), linearToSrgb(c[1]), linearToSrgb(c[2])};
}
inline Rgb srgbDecode(const Rgb& c) {
  return {srgbToLinear(c[0]), srgbToLinear(c[1]), srgbToLinear(c[2])};
}

}  // namespace fx::ref
