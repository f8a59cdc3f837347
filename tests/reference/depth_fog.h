// Double-precision reference of effects/depth_fog (formulas in its effect.json description and
// docs/effects/depth_fog.md), on top of tests/reference/camera.h, plus a numerical quadrature of
// the height-fog integral that the tests hold the closed form to.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "tests/reference/camera.h"

namespace fx::ref {

struct DepthFogParams {
  bool height = true;  // mode: height (else exponential)
  std::array<double, 3> color{0.55, 0.62, 0.7};
  double density = 0.08, heightFalloff = 0.35, baseHeight = 0.0, start = 0.0;
  bool keepSky = false;
};

// (1 - exp(-x)) / x, exact in double through expm1.
inline double attenuationMean(double x) { return x == 0.0 ? 1.0 : -std::expm1(-x) / x; }

// tau for `len` units of fog along a ray of world y component rayY whose lower end is at yLow.
inline double opticalDepth(const DepthFogParams& p, double len, double yLow, double rayY) {
  if (!(len > 0.0)) return 0.0;
  if (!p.height || p.heightFalloff <= 0.0) return p.density * len;
  const double sigma =
      p.density * std::exp(std::min(-p.heightFalloff * (yLow - p.baseHeight), 60.0));
  return sigma * len * attenuationMean(p.heightFalloff * std::abs(rayY) * len);
}

// The same integral by composite Simpson's rule over n intervals, from the near end (height
// yNear) to the far end: for checking the closed form, not for the GPU comparison.
inline double opticalDepthQuadrature(const DepthFogParams& p, double len, double yNear, double rayY,
                                     int n = 20000) {
  auto sigma = [&](double s) {
    const double y = yNear + rayY * s;
    return p.height ? p.density * std::exp(-p.heightFalloff * (y - p.baseHeight)) : p.density;
  };
  const double h = len / n;
  double sum = sigma(0.0) + sigma(len);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * sigma(k * h);
  return sum * h / 3.0;
}

struct FogPixel {
  double transmittance = 1.0;  // T
  bool sky = false;
};

// T at uv and window depth d under camera c.
inline FogPixel fogTransmittance(const DepthFogParams& p, const CameraParams& c, double u, double v,
                                 double d) {
  FogPixel f;
  if (!(d < 1.0)) {
    f.sky = true;
    f.transmittance = p.keepSky ? 1.0 : 0.0;
    return f;
  }
  const double len = std::max(viewDistance(c, u, v, d) - p.start, 0.0);
  const Vec3 ray = viewRay(c, u, v);
  const double yFar = worldPosition(c, u, v, d)[1], yNear = yFar - ray[1] * len;
  f.transmittance = std::exp(-opticalDepth(p, len, std::min(yFar, yNear), ray[1]));
  return f;
}

// out.rgb for input colour `in` (one channel k) and T.
inline double fogChannel(const DepthFogParams& p, double in, int k, double t) {
  if (!(t > 0.0)) return p.color[size_t(k)];
  return in * t + p.color[size_t(k)] * (1.0 - t);
}

}  // namespace fx::ref
