// Double-precision reference of effects/color_grade, step by step in the order its effect.json
// documents. The LUT lookup is engine/effect/cube_lut.h's sampleCube.
#pragma once

#include "engine/effect/cube_lut.h"
#include "tests/reference/color.h"

namespace fx::ref {

struct ColorGradeParams {
  const effect::CubeLut* lut = nullptr;
  bool lutSrgb = true;  // lut_space: srgb (true) or linear
  double lutStrength = 1.0, contrast = 1.0, brightness = 0.0, saturation = 1.0, hueShift = 0.0;
  Rgb balance = {1.0, 1.0, 1.0};
};

// sampleCube inside the domain; outside, the clamped lookup plus the excess (the shader's rule).
inline Rgb lutLookup(const effect::CubeLut& lut, const Rgb& e) {
  const std::array<double, 3> s = effect::sampleCube(lut, e[0], e[1], e[2]);
  Rgb out;
  for (size_t i = 0; i < 3; ++i)
    out[i] = s[i] + (e[i] - std::clamp(e[i], double(lut.domainMin[i]), double(lut.domainMax[i])));
  return out;
}

// `scale`, if given, receives the largest |channel| met before the LUT: saturation and the hue
// rotation mix channels, so fp32 rounding in every output channel is relative to it.
inline Rgb colorGrade(const ColorGradeParams& p, const float* rgb, double* scale = nullptr) {
  double big = 0;
  auto track = [&](const Rgb& c) {
    for (double v : c) big = std::max(big, std::abs(v));
  };
  Rgb c;
  for (size_t i = 0; i < 3; ++i)
    c[i] = sanitize(rgb[i], 0.0) * p.balance[i] * std::exp2(p.brightness);
  if (p.contrast != 1.0)
    for (double& v : c) {
      const double m = std::abs(v) / 0.18;
      v = m > 0.0 ? (v < 0 ? -1.0 : 1.0) * 0.18 * std::pow(m, p.contrast) : 0.0;
    }
  track(c);
  const double y = luminance(c);
  for (double& v : c) v = y + (v - y) * p.saturation;
  track(c);
  if (p.hueShift != 0.0) c = hueRotate(c, p.hueShift);
  track(c);
  if (scale) *scale = big;
  if (p.lutStrength > 0.0) {
    Rgb g = lutLookup(*p.lut, p.lutSrgb ? srgbEncode(c) : c);
    if (p.lutSrgb) g = srgbDecode(g);
    for (size_t i = 0; i < 3; ++i) c[i] += (g[i] - c[i]) * p.lutStrength;
  }
  for (double& v : c) v = sanitize(v, 0.0);
  return c;
}

}  // namespace fx::ref
