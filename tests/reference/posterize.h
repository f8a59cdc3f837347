// Double-precision reference of effects/posterize and effects/common/oklab.glsl (formulas in
// posterize's effect.json description; Oklab matrices from Ottosson 2020).
#pragma once

#include <algorithm>
#include <cmath>

#include "tests/reference/color.h"
#include "tests/reference/noise.h"

namespace fx::ref {

inline Rgb linearToOklab(const Rgb& c) {
  Rgb lms = {0.4122214708 * c[0] + 0.5363325363 * c[1] + 0.0514459929 * c[2],
             0.2119034982 * c[0] + 0.6806995451 * c[1] + 0.1073969566 * c[2],
             0.0883024619 * c[0] + 0.2817188376 * c[1] + 0.6299787005 * c[2]};
  for (double& v : lms) v = std::cbrt(v);
  return {0.2104542553 * lms[0] + 0.7936177850 * lms[1] - 0.0040720468 * lms[2],
          1.9779984951 * lms[0] - 2.4285922050 * lms[1] + 0.4505937099 * lms[2],
          0.0259040371 * lms[0] + 0.7827717662 * lms[1] - 0.8086757660 * lms[2]};
}

inline Rgb oklabToLinear(const Rgb& lab) {
  Rgb lms = {lab[0] + 0.3963377774 * lab[1] + 0.2158037573 * lab[2],
             lab[0] - 0.1055613458 * lab[1] - 0.0638541728 * lab[2],
             lab[0] - 0.0894841775 * lab[1] - 1.2914855480 * lab[2]};
  for (double& v : lms) v = v * v * v;
  return {4.0767416621 * lms[0] - 3.3077115913 * lms[1] + 0.2309699292 * lms[2],
          -1.2684380046 * lms[0] + 2.6097574011 * lms[1] - 0.3413193965 * lms[2],
          -0.0041960863 * lms[0] - 0.7034186147 * lms[1] + 1.7076147010 * lms[2]};
}

enum class Dither { none, ordered, noise };

struct PosterizeParams {
  int levels = 5;
  bool oklab = false;
  Dither dither = Dither::none;
};

// The 8x8 Bayer index 0..63 of GL pixel (x, y).
inline int bayer8(int x, int y) {
  const int yy = y & 7, xy = (x & 7) ^ yy;
  return ((xy & 1) << 5) | ((yy & 1) << 4) | ((xy & 2) << 2) | ((yy & 2) << 1) | ((xy & 4) >> 1) |
         ((yy & 4) >> 2);
}

inline double posterizeThreshold(const PosterizeParams& p, int x, int y) {
  if (p.dither == Dither::ordered) return (bayer8(x, y) + 0.5) / 64.0;
  if (p.dither == Dither::noise) return whiteNoise(x, y, 0, 0x706f7374u)[0];
  return 0.5;
}

// The quantised value and how far v (n - 1) + t lies from the nearest step of floor(), in
// units of v: a GPU value within a few ulps of a step may round either way.
struct Quantised {
  double value = 0, margin = 1;
};

inline Quantised quantise(int levels, double v, double t) {
  if (levels <= 1) return {0.5, 1.0};
  const double n = levels - 1, x = v * n + t, f = std::floor(x);
  return {f / n, std::min(x - f, f + 1.0 - x) / n};
}

inline double unitValue(double v) { return std::isnan(v) ? 0.0 : std::clamp(v, 0.0, 1.0); }

// The output rgb of display value c at GL pixel (x, y), and the smallest margin of the values
// it quantised.
inline Rgb posterize(const PosterizeParams& p, Rgb c, int x, int y, double* margin) {
  for (double& v : c) v = unitValue(v);
  const double t = posterizeThreshold(p, x, y);
  *margin = 1.0;
  if (p.oklab) {
    Rgb lab = linearToOklab(srgbDecode(c));
    const Quantised q = quantise(p.levels, std::clamp(lab[0], 0.0, 1.0), t);
    lab[0] = q.value;
    *margin = q.margin;
    Rgb lin = oklabToLinear(lab);
    for (double& v : lin) v = std::clamp(v, 0.0, 1.0);
    return srgbEncode(lin);
  }
  for (double& v : c) {
    const Quantised q = quantise(p.levels, v, t);
    v = q.value;
    *margin = std::min(*margin, q.margin);
  }
  return c;
}

}  // namespace fx::ref
