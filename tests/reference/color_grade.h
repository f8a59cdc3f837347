// Double-precision reference of effects/color_grade, step by step in the order its effect.json
// documents. The trilinear LUT lookup is engine/effect/cube_lut.h's sampleCube; the tetrahedral
// one (lut_interp tetrahedral) is sampleTetrahedral below.
#pragma once

#include "engine/effect/cube_lut.h"
#include "tests/reference/color.h"

namespace fx::ref {

struct ColorGradeParams {
  const effect::CubeLut* lut = nullptr;
  bool lutSrgb = true;  // lut_space: srgb (true) or linear
  double lutStrength = 1.0, contrast = 1.0, brightness = 0.0, saturation = 1.0, hueShift = 0.0;
  Rgb balance = {1.0, 1.0, 1.0};
  bool tetrahedral = false;  // lut_interp: tetrahedral (true) or trilinear
};

// Tetrahedral interpolation (Kasson, Nin, Plouffe, Hafner 1995), as color_grade.glsl's
// lut_tetrahedral: the lattice cell as engine/effect/cube_lut.h's cubeCell finds it, and the
// tetrahedron of the cell picked by the order of the fractional parts f1 >= f2 >= f3 (ties
// resolved by the shader's >= comparisons; any order gives the same value at a tie), with
// weights 1 - f1, f1 - f2, f2 - f3 and f3 on corners 000, +a1, +a1+a2 and 111.
inline std::array<double, 3> sampleTetrahedral(const effect::CubeLut& lut, double r, double g,
                                               double b) {
  const effect::CubeCell cell = effect::cubeCell(lut, r, g, b);
  const int* i0 = cell.corner;
  const double* f = cell.frac;
  // Axis order by descending fraction, with the shader's tie-breaking (its >= comparisons).
  int order[3];
  if (f[0] >= f[1]) {
    if (f[1] >= f[2])
      order[0] = 0, order[1] = 1, order[2] = 2;
    else if (f[0] >= f[2])
      order[0] = 0, order[1] = 2, order[2] = 1;
    else
      order[0] = 2, order[1] = 0, order[2] = 1;
  } else {
    if (f[2] >= f[1])
      order[0] = 2, order[1] = 1, order[2] = 0;
    else if (f[2] >= f[0])
      order[0] = 1, order[1] = 2, order[2] = 0;
    else
      order[0] = 1, order[1] = 0, order[2] = 2;
  }
  int corner[3] = {i0[0], i0[1], i0[2]};
  std::array<double, 3> out = {0, 0, 0};
  auto add = [&](double w) {
    if (w == 0.0) return;
    const float* v = lut.at(corner[0], corner[1], corner[2]);
    for (int c = 0; c < 3; ++c) out[size_t(c)] += w * double(v[c]);
  };
  add(1.0 - f[order[0]]);
  for (int k = 0; k < 3; ++k) {
    ++corner[order[k]];
    add(f[order[k]] - (k < 2 ? f[order[k + 1]] : 0.0));
  }
  return out;
}

// sampleCube inside the domain; outside, the clamped lookup plus the excess (the shader's rule).
inline Rgb lutLookup(const effect::CubeLut& lut, const Rgb& e, bool tetrahedral = false) {
  const std::array<double, 3> s = tetrahedral ? sampleTetrahedral(lut, e[0], e[1], e[2])
                                              : effect::sampleCube(lut, e[0], e[1], e[2]);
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
    Rgb g = lutLookup(*p.lut, p.lutSrgb ? srgbEncode(c) : c, p.tetrahedral);
    if (p.lutSrgb) g = srgbDecode(g);
    for (size_t i = 0; i < 3; ++i) c[i] += (g[i] - c[i]) * p.lutStrength;
  }
  for (double& v : c) v = sanitize(v, 0.0);
  return c;
}

}  // namespace fx::ref
