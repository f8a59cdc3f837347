// Test-side helpers shared by the sharpen, edge, fxaa and kuwahara GPU tests: an image with the
// hard values of issue 12 planted in it, and a comparison with a double reference that treats
// NaN and Inf as values the GPU must reproduce exactly.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/reference/blur_testing.h"

namespace fx::test {

struct Planted {
  int x, y, c;
  float v;
};

// NaN, +Inf, -Inf, 1e6, a negative value and alpha 0, at fixed places of a w x h image (w, h >=
// 40).
inline std::vector<Planted> hardValues() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  return {{10, 10, 0, nan},  {25, 12, 1, inf},  {12, 30, 2, -inf},
          {30, 30, 0, 1e6f}, {5, 20, 1, -3.0f}, {33, 6, 3, 0.0f}};
}

inline Image withHardValues(Image img) {
  for (const Planted& p : hardValues()) img.pixel(p.x, p.y)[p.c] = p.v;
  return img;
}

// Where the reference is NaN the GPU must be NaN, where it is +-Inf the same Inf; elsewhere
// |gpu - ref| <= tol(x, y, c, ref). Returns the number of failing channels (the first few are
// reported with their position).
template <class Tol>
int checkNearBy(const Image& gpu, const ref::ImageD& ref, Tol&& tol, const std::string& what,
                int channels = 4) {
  int bad = 0;
  double worst = 0.0;
  for (int y = 0; y < gpu.height; ++y)
    for (int x = 0; x < gpu.width; ++x)
      for (int c = 0; c < channels; ++c) {
        const double g = gpu.pixel(x, y)[c], r = ref.at(x, y, c);
        bool ok;
        if (std::isnan(r))
          ok = std::isnan(g);
        else if (std::isinf(r))
          ok = g == r;
        else {
          const double e = std::abs(g - r), t = tol(x, y, c, r);
          ok = e <= t;
          if (std::isfinite(e) && t > 0) worst = std::max(worst, e / t);
        }
        if (!ok && ++bad <= 5)
          MESSAGE(what << ": " << x << "," << y << " c" << c << ": gpu " << g << ", ref " << r);
      }
  if (std::getenv("FX_EFFECT_ERRORS"))
    MESSAGE(what << ": worst error " << worst << " of the tolerance");
  return bad;
}

// The same with |gpu - ref| <= absTol + relTol * |ref|.
inline int checkNear(const Image& gpu, const ref::ImageD& ref, double absTol, double relTol,
                     const std::string& what, int channels = 4) {
  return checkNearBy(
      gpu, ref, [&](int, int, int, double r) { return absTol + relTol * std::abs(r); }, what,
      channels);
}

}  // namespace fx::test
