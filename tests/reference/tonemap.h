// Double-precision reference of effects/tonemap (see its effect.json for the definition and
// tonemap.glsl for the sources of each curve).
#pragma once

#include <string>

#include "tests/reference/color.h"

namespace fx::ref {

enum class Tonemap {
  reinhard,
  reinhard_extended,
  aces_narkowicz,
  aces_hill,
  hable,
  pbr_neutral,
  agx
};

inline const char* tonemapName(Tonemap op) {
  static const char* names[] = {
      "reinhard", "reinhard_extended", "aces_narkowicz", "aces_hill", "hable", "pbr_neutral",
      "agx"};
  return names[int(op)];
}

struct TonemapParams {
  Tonemap op = Tonemap::aces_hill;
  double exposure = 0.0;  // stops
  double white = 4.0;
  double hableWhite = 11.2;
  int lutSize = 0;  // curve: analytic (0) or lut with this many nodes
};

inline Rgb mul3(const double m[3][3], const Rgb& v) {
  Rgb out;
  for (size_t i = 0; i < 3; ++i) out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return out;
}

inline double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

inline double hableCurve(double x) {
  const double A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
  return (x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F) - E / F;
}

// Hill's ACES fit matrices (rows of BakingLab's ACESInputMat / ACESOutputMat).
inline constexpr double kAcesIn[3][3] = {
    {0.59719, 0.35458, 0.04823}, {0.07600, 0.90834, 0.01566}, {0.02840, 0.13383, 0.83777}};
inline constexpr double kAcesOut[3][3] = {
    {1.60475, -0.53108, -0.07367}, {-0.10208, 1.10813, -0.00605}, {-0.00327, -0.07276, 1.07602}};
// AgX inset and outset matrices (rows; Wrensch's GLSL mat3 literals are columns).
inline constexpr double kAgxInset[3][3] = {
    {0.842479062253094, 0.0784335999999992, 0.0792237451477643},
    {0.0423282422610123, 0.878468636469772, 0.0791661274605434},
    {0.0423756549057051, 0.0784336, 0.879142973793104}};
inline constexpr double kAgxOutset[3][3] = {
    {1.19687900512017, -0.0980208811401368, -0.0990297440797205},
    {-0.0528968517574562, 1.15190312990417, -0.0989611768448433},
    {-0.0529716355144438, -0.0980434501171241, 1.15107367264116}};

inline double acesHillFit(double c) {  // RRTAndODTFit
  return (c * (c + 0.0245786) - 0.000090537) / (c * (0.983729 * c + 0.4329510) + 0.238081);
}

inline double agxSigmoid(double c) {
  const double minEv = -12.47393, maxEv = 4.026069;
  c = std::clamp(std::log2(std::max(c, 1e-10)), minEv, maxEv);
  c = (c - minEv) / (maxEv - minEv);
  const double c2 = c * c, c4 = c2 * c2;
  return 15.5 * c4 * c2 - 40.14 * c4 * c + 31.96 * c4 - 6.868 * c2 * c + 0.4298 * c2 + 0.1191 * c -
         0.00232;
}

// The per-channel curve that curve "lut" bakes (tonemap_curves.glsl's tm_lut_curve): the
// operator for the per-channel ones, Hill's fit and AgX's sigmoid between their matrices.
inline double lutCurve(const TonemapParams& p, double x) {
  switch (p.op) {
    case Tonemap::reinhard: return x / (1.0 + x);
    case Tonemap::reinhard_extended:
      return std::min(x * (1.0 + x / (p.white * p.white)) / (1.0 + x), 1.0);
    case Tonemap::aces_narkowicz:
      return clamp01(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14));
    case Tonemap::aces_hill: return acesHillFit(x);
    case Tonemap::hable: return clamp01(hableCurve(2.0 * x) / hableCurve(p.hableWhite));
    case Tonemap::pbr_neutral: return x;  // not per channel: never baked
    case Tonemap::agx: return agxSigmoid(x);
  }
  return x;
}

// The LUT's domain in stops (tonemap_curves.glsl's TM_LUT_MIN_STOPS, TM_LUT_MAX_STOPS).
inline constexpr double kLutMinStops = -12.0, kLutMaxStops = 12.0;

// curve "lut" in double precision: p.lutSize nodes at 2^u, u spread evenly over the domain,
// linear between nodes in u; the last node above the domain; below it, linear in x between the
// curve at 0 and the first node (tonemap.glsl's tm_lut_at).
inline double lutAt(const TonemapParams& p, double x) {
  const double lo = std::exp2(kLutMinStops);
  if (x < lo) return lutCurve(p, 0.0) + (lutCurve(p, lo) - lutCurve(p, 0.0)) * (x / lo);
  const int n = p.lutSize;
  const double t =
      std::clamp((std::log2(x) - kLutMinStops) / (kLutMaxStops - kLutMinStops), 0.0, 1.0);
  const double pos = t * (n - 1);
  const int i = std::min(int(std::floor(pos)), n - 2);
  const double f = pos - i;
  auto node = [&](int k) {
    return lutCurve(p, std::exp2(kLutMinStops + (kLutMaxStops - kLutMinStops) * k / (n - 1)));
  };
  return node(i) + (node(i + 1) - node(i)) * f;
}

// Exposed scene value (>= 0) -> linear display value in [0, 1].
inline Rgb tonemapCurve(const TonemapParams& p, Rgb x) {
  Rgb y;
  const bool perChannel =
      p.op != Tonemap::aces_hill && p.op != Tonemap::agx && p.op != Tonemap::pbr_neutral;
  if (p.lutSize > 0 && perChannel) {
    for (size_t i = 0; i < 3; ++i) y[i] = lutAt(p, x[i]);
    return y;
  }
  switch (p.op) {
    case Tonemap::reinhard:
      for (size_t i = 0; i < 3; ++i) y[i] = x[i] / (1.0 + x[i]);
      return y;
    case Tonemap::reinhard_extended:
      for (size_t i = 0; i < 3; ++i)
        y[i] = std::min(x[i] * (1.0 + x[i] / (p.white * p.white)) / (1.0 + x[i]), 1.0);
      return y;
    case Tonemap::aces_narkowicz:
      for (size_t i = 0; i < 3; ++i)
        y[i] = clamp01(x[i] * (2.51 * x[i] + 0.03) / (x[i] * (2.43 * x[i] + 0.59) + 0.14));
      return y;
    case Tonemap::aces_hill: {
      Rgb v = mul3(kAcesIn, x);
      for (double& c : v) c = p.lutSize > 0 ? lutAt(p, c) : acesHillFit(c);
      v = mul3(kAcesOut, v);
      for (double& c : v) c = clamp01(c);
      return v;
    }
    case Tonemap::hable:
      for (size_t i = 0; i < 3; ++i)
        y[i] = clamp01(hableCurve(2.0 * x[i]) / hableCurve(p.hableWhite));
      return y;
    case Tonemap::pbr_neutral: {
      const double ks = 0.8 - 0.04, kd = 0.15, d = 1.0 - ks;
      const double m = std::min({x[0], x[1], x[2]});
      const double f = m < 0.08 ? m - 6.25 * m * m : 0.04;
      for (double& c : x) c -= f;
      const double peak = std::max({x[0], x[1], x[2]});
      if (peak <= ks) return x;
      const double pn = 1.0 - d * d / (peak + d - ks);
      const double g = 1.0 / (kd * (peak - pn) + 1.0);
      for (size_t i = 0; i < 3; ++i) y[i] = clamp01(x[i] * (pn / peak) * g + pn * (1.0 - g));
      return y;
    }
    case Tonemap::agx: {
      Rgb v = mul3(kAgxInset, x);
      for (double& c : v) c = p.lutSize > 0 ? lutAt(p, c) : agxSigmoid(c);
      v = mul3(kAgxOutset, v);
      for (double& c : v) c = clamp01(std::pow(std::max(c, 0.0), 2.2));
      return v;
    }
  }
  return x;
}

// The whole effect on one pixel: sanitise, expose, curve, sRGB-encode. Returns encoded RGB.
inline Rgb tonemap(const TonemapParams& p, const float* rgb) {
  Rgb x;
  for (size_t i = 0; i < 3; ++i) {
    const double v = rgb[i];
    x[i] = std::isnan(v) ? 0.0 : std::clamp(v, 0.0, kHalfMax);
    x[i] = std::min(x[i] * std::exp2(p.exposure), kHalfMax);
  }
  Rgb y = tonemapCurve(p, x);
  for (double& c : y) c = linearToSrgb(clamp01(c));
  return y;
}

inline double tonemapAlpha(float a) { return std::isnan(a) ? 0.0 : clamp01(a); }

}  // namespace fx::ref
