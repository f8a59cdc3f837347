// Double-precision reference of effects/underwater (formulas in its effect.json description and
// docs/effects/underwater.md): the wobble's read offset, the caustic light from
// tests/reference/gradient_noise.h, and Beer-Lambert absorption per channel.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "tests/reference/gradient_noise.h"

namespace fx::ref {

struct UnderwaterParams {
  double wobble = 0.003, wobbleFrequency = 5.0, wobbleSpeed = 0.4;
  double blur = 1.2;
  std::array<double, 3> waterColor{0.02, 0.16, 0.2};
  std::array<double, 3> absorption{0.35, 0.09, 0.07};
  bool useDepth = true;
  double waterDistance = 4.0;
  double caustics = 0.6, causticScale = 6.0, causticSpeed = 0.5;
};

inline double fractPart(double x) { return x - std::floor(x); }

// The wobble's read offset in pixels at uv (u, v) of a width x height image at time t.
inline std::array<double, 2> wobbleOffset(const UnderwaterParams& p, double u, double v, int width,
                                          int height, double t) {
  const double tau = 2.0 * std::acos(-1.0), aspect = double(width) / height;
  const double px = fractPart(p.wobbleFrequency * v + fractPart(p.wobbleSpeed * t));
  const double py = fractPart(p.wobbleFrequency * u * aspect + fractPart(0.8 * p.wobbleSpeed * t));
  const double a = p.wobble * height;
  return {a * std::sin(tau * px), a * std::sin(tau * py + 0.25 * tau)};
}

// The caustic light c in [0, 1] at uv and time t.
inline double causticLight(const UnderwaterParams& p, double u, double v, int width, int height,
                           double t) {
  const double qx = u * width / height * p.causticScale, qy = v * p.causticScale;
  const double s = p.causticSpeed * t;
  const double a = gradientNoise(qx, qy, s);
  const double b = gradientNoise(qx * 1.37 + 17.3, qy * 1.37 + 5.1, 0.7 * s + 11.0);
  const double ra = std::pow(std::clamp(1.0 - std::abs(a), 0.0, 1.0), 8.0);
  const double rb = std::pow(std::clamp(1.0 - std::abs(b), 0.0, 1.0), 8.0);
  return 0.5 * (ra + rb);
}

// Beer-Lambert: the fraction of channel k's light that crosses `distance`.
inline double waterTransmittance(const UnderwaterParams& p, int k, double distance) {
  return std::exp(-p.absorption[size_t(k)] * std::max(distance, 0.0));
}

// The water pass for channel k: the lit surface colour, absorbed, and the water's own colour.
inline double waterChannel(const UnderwaterParams& p, int k, double in, double caustic,
                           double distance) {
  const double lit = p.caustics > 0.0 ? in * (1.0 + p.caustics * caustic) : in;
  const double t = waterTransmittance(p, k, distance);
  if (!(t > 0.0)) return p.waterColor[size_t(k)];
  return lit * t + p.waterColor[size_t(k)] * (1.0 - t);
}

}  // namespace fx::ref
