// Double-precision reference of effects/depth_of_field for its analytic cases: the signed circle
// of confusion of a thin lens (or of the manual ranges) at a view distance, the window depth of
// a fronto-parallel plane, and the coverage of a disc by a half-plane, which is both the far
// field's blur of a straight colour edge and the near field's spread over what lies behind it.
#pragma once

#include <algorithm>
#include <cmath>

namespace fx::ref {

struct DofParams {
  bool manual = false;
  double focalLength = 50.0, fNumber = 2.0, focusDistance = 5.5, sensorHeight = 24.0;  // mm, m
  double nearStart = 0.5, nearEnd = 3.0, farStart = 8.0, farEnd = 20.0;                // m
  double maxRadius = 16.0;                   // full-resolution pixels
  double nearPlane = 0.1, farPlane = 100.0;  // the camera's clip planes (the executor's defaults)
};

// Window depth in [0, 1] of view distance z under a GL perspective projection with the given
// clip planes (depth range [0, 1]; tests/reference/camera.h's projectionMatrix):
// d = f (z - n) / ((f - n) z), 0 at the near plane, 1 at the far plane.
inline double dofWindowDepth(const DofParams& p, double z) {
  const double n = p.nearPlane, f = p.farPlane;
  return f * (z - n) / ((f - n) * z);
}

// The inverse: z = n f / (f - d (f - n)).
inline double dofViewDistance(const DofParams& p, double d) {
  const double n = p.nearPlane, f = p.farPlane;
  return n * f / (f - d * (f - n));
}

// The unclamped signed CoC radius in pixels of an image `height` pixels tall at view distance
// z: the thin lens's disc of diameter A f (z - zf) / (z (zf - f)) on the sensor (A = f / N),
// halved and scaled from the sensor height to the image height; or the manual ramps, full blur
// (max_radius) at and before near_start and at and beyond far_end.
inline double dofCocUnclamped(const DofParams& p, double z, double height) {
  if (p.manual) {
    const double n =
        std::clamp((p.nearEnd - z) / std::max(p.nearEnd - p.nearStart, 1e-6), 0.0, 1.0);
    const double f = std::clamp((z - p.farStart) / std::max(p.farEnd - p.farStart, 1e-6), 0.0, 1.0);
    return p.maxRadius * (f - n);
  }
  const double f = p.focalLength * 1e-3;
  const double zf = std::max(p.focusDistance, 1.001 * f);
  const double diameter = (f / p.fNumber) * f * (z - zf) / (z * (zf - f));
  return 0.5 * diameter / (p.sensorHeight * 1e-3) * height;
}

inline double dofCoc(const DofParams& p, double z, double height) {
  return std::clamp(dofCocUnclamped(p, z, height), -p.maxRadius, p.maxRadius);
}

// The fraction of a disc of radius r whose centre lies at signed distance s inside a half-plane
// (s < 0: outside it): 1/2 on the edge, the circular segment (r^2 acos(t) - t r sqrt(r^2 - t^2))
// / (pi r^2) with t = |s| outside, one minus that inside.
inline double dofHalfPlaneCoverage(double s, double r) {
  if (r <= 0.0) return s >= 0.0 ? 1.0 : 0.0;
  const double t = std::min(std::abs(s), r);
  const double segment = (r * r * std::acos(t / r) - t * std::sqrt(r * r - t * t)) / (M_PI * r * r);
  return s >= 0.0 ? 1.0 - segment : segment;
}

}  // namespace fx::ref
