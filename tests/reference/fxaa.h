// Double-precision CPU reference of the fxaa effect (effects/fxaa/fxaa.glsl), step for step.
// FXAA is a chain of comparisons (contrast, orientation, side, the end-of-edge stops, the span's
// sign); where one of them is closer to its threshold than fp32 can decide, the GPU may rightly
// take the other branch. The reference marks such pixels `fragile` (and gives every other pixel
// its own error bound), so tests compare exactly what a correct fp32 implementation must match.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tests/reference/blur.h"
#include "tests/reference/color.h"

namespace fx::ref {

struct FxaaParams {
  int searchSteps = 8;
  double edgeThreshold = 0.125, edgeThresholdMin = 0.0312, subpix = 0.75;
};

struct FxaaResult {
  ImageD output;
  std::vector<char> fragile;  // per pixel: some decision within kFxaaMargin of its threshold
  std::vector<double> tol;    // per pixel: the bound on |gpu - ref| of its colour channels
  int fragileCount = 0;
};

// How close to a threshold fp32 luma may land on the other side: taps are within 2^-20 of the
// double value (pow), and the decisions compare sums of at most 8 taps: 8 * 2^-20 < 1e-5. Ten
// times that keeps the count of fragile pixels honest without hiding a wrong branch.
inline constexpr double kFxaaMargin = 1e-4;

inline int fxaaStepLength(int k) { return k < 4 ? 1 : k < 6 ? 2 : k < 8 ? 4 : 8; }

// In GL order (row 0 at the bottom): FXAA breaks ties towards -y and the negative search
// direction, so the reference must see the rows as the GPU does.
inline FxaaResult fxaaGl(const ImageD& in, const FxaaParams& p) {
  FxaaResult r;
  r.output = in;
  r.fragile.assign(size_t(in.width) * size_t(in.height), 0);
  r.tol.assign(r.fragile.size(), 0.0);
  auto lum = [&](int x, int y) {
    return luminance({in.clamped(x, y, 0), in.clamped(x, y, 1), in.clamped(x, y, 2)});
  };
  auto luma = [&](int x, int y, double fallback) {
    const double l = lum(x, y);
    if (!std::isfinite(l)) return fallback;
    const double v = std::clamp(l, 0.0, 1.0);
    return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  };
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const size_t id = size_t(y) * size_t(in.width) + size_t(x);
      if (!std::isfinite(lum(x, y))) continue;
      double margin = std::numeric_limits<double>::infinity();
      // a >= b, noting how close the call was. An exact tie is not fragile: it comes from equal
      // taps (flat areas, two-level edges), which fp32 sees as equal too, and takes the same
      // branch.
      auto note = [&](double d) {
        if (d != 0.0) margin = std::min(margin, std::abs(d));
      };
      auto decide = [&](double a, double b) {
        note(a - b);
        return a >= b;
      };
      const double lM = luma(x, y, 0.0);
      const double lN = luma(x, y + 1, lM), lS = luma(x, y - 1, lM);
      const double lE = luma(x + 1, y, lM), lW = luma(x - 1, y, lM);
      const double hi = std::max({lM, lN, lS, lE, lW}), lo = std::min({lM, lN, lS, lE, lW});
      const double range = hi - lo;
      const bool skip = !decide(range, std::max(p.edgeThresholdMin, hi * p.edgeThreshold));
      r.tol[id] = 1e-6 * (1.0 + std::abs(in.at(x, y, 0)) + std::abs(in.at(x, y, 1)) +
                          std::abs(in.at(x, y, 2)));
      if (skip) {
        r.fragile[id] = margin < kFxaaMargin;
        r.fragileCount += r.fragile[id];
        continue;
      }
      const double lNW = luma(x - 1, y + 1, lM), lNE = luma(x + 1, y + 1, lM);
      const double lSW = luma(x - 1, y - 1, lM), lSE = luma(x + 1, y - 1, lM);
      const double lowpass = (2.0 * (lN + lS + lE + lW) + lNW + lNE + lSW + lSE) / 12.0;
      double sub = std::clamp(std::abs(lowpass - lM) / range, 0.0, 1.0);
      sub = (-2.0 * sub + 3.0) * sub * sub;
      const double subOffset = sub * sub * p.subpix;
      const double horizontal = std::abs(lNW - 2.0 * lW + lSW) +
                                2.0 * std::abs(lN - 2.0 * lM + lS) + std::abs(lNE - 2.0 * lE + lSE);
      const double vertical = std::abs(lNW - 2.0 * lN + lNE) + 2.0 * std::abs(lW - 2.0 * lM + lE) +
                              std::abs(lSW - 2.0 * lS + lSE);
      const bool horz = decide(horizontal, vertical);
      const double l1 = horz ? lS : lW, l2 = horz ? lN : lE;
      const double g1 = std::abs(l1 - lM), g2 = std::abs(l2 - lM);
      const bool first = decide(g1, g2);
      const int ax = horz ? 0 : (first ? -1 : 1), ay = horz ? (first ? -1 : 1) : 0;
      const int sx = horz ? 1 : 0, sy = horz ? 0 : 1;
      const double lSide = first ? l1 : l2;
      const double gradient = 0.25 * std::max(g1, g2);
      const double edgeMean = 0.5 * (lM + lSide);
      double endN = 0.0, endP = 0.0;
      int distN = 0, distP = 0;
      bool doneN = false, doneP = false;
      for (int k = 0; k < p.searchSteps; ++k) {
        const int len = fxaaStepLength(k);
        if (!doneN) {
          distN += len;
          const int qx = x - distN * sx, qy = y - distN * sy;
          endN = 0.5 * (luma(qx, qy, lM) + luma(qx + ax, qy + ay, lSide)) - edgeMean;
          doneN = decide(std::abs(endN), gradient);
        }
        if (!doneP) {
          distP += len;
          const int qx = x + distP * sx, qy = y + distP * sy;
          endP = 0.5 * (luma(qx, qy, lM) + luma(qx + ax, qy + ay, lSide)) - edgeMean;
          doneP = decide(std::abs(endP), gradient);
        }
        if (doneN && doneP) break;
      }
      const bool nearN = distN < distP;
      const double dist = std::min(distN, distP);
      const double endLuma = nearN ? endN : endP;
      note(lM - edgeMean);
      note(endLuma);
      const bool good = ((lM - edgeMean) < 0.0) != (endLuma < 0.0);
      const double edgeOffset = good ? 0.5 - dist / double(distN + distP) : 0.0;
      const double offset = std::max(edgeOffset, subOffset);
      r.fragile[id] = margin < kFxaaMargin;
      r.fragileCount += r.fragile[id];
      const int nx = std::clamp(x + ax, 0, in.width - 1), ny = std::clamp(y + ay, 0, in.height - 1);
      if (!std::isfinite(lum(nx, ny))) continue;
      // The offset's error: the sub-pixel term's slope is at most 3 / range per unit of luma
      // error (smoothstep' <= 1.5, squared: x2), with luma errors of 2^-20 per tap (taps
      // averaged: <= 2^-20 in all); times |side - centre|, plus fp32 rounding of the blend.
      double span = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double a = in.at(x, y, c), b = in.at(nx, ny, c);
        r.output.at(x, y, c) = a + offset * (b - a);
        span = std::max(span, std::abs(b - a));
      }
      r.tol[id] +=
          4.0 * (3.0 / range * std::ldexp(1.0, -20)) * span + 4.0 * std::ldexp(1.0, -24) * span;
    }
  return r;
}

// In image order (top row first), as tests hold images: flipped to GL order and back.
inline FxaaResult fxaa(const ImageD& in, const FxaaParams& p) {
  return flipResultY(fxaaGl(flipY(in), p));
}

}  // namespace fx::ref
