// Double-precision references of the two motion blurs. effects/motion_blur_feedback: one step of
// the recurrence, and the round-toward-zero fp16 store of the GPU (docs/gl-notes.md, "fp16 stores
// round toward zero") for the rgba16f accumulator. effects/motion_blur: every pass of the
// reconstruction filter (pack, 8x8 tile max, neighbour max, gather), with the bound each pixel
// may differ from fp32 by (docs/effects/motion_blur.md).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "tests/reference/blur.h"
#include "tests/reference/color.h"
#include "tests/reference/noise.h"

namespace fx::ref {

// acc_0 = clean(x_0), acc_n = mix(clean(x_n), acc_(n-1), blend); a non-finite channel of x
// takes the previous accumulated value (0 on the first frame), finite ones clamp to +-65504.
inline double motionBlurStep(double x, double prev, bool historyValid, double blend) {
  if (!historyValid) prev = 0.0;
  const double clean = sanitize(x, prev);
  return historyValid ? clean + (prev - clean) * blend : clean;
}

// `v` (finite, |v| <= 65504) rounded toward zero to the nearest fp16 value.
inline double halfRoundTowardZero(double v) {
  const double a = std::abs(v);
  if (a == 0.0) return 0.0;
  int e = 0;
  std::frexp(a, &e);                                          // a = m * 2^e, m in [0.5, 1)
  const double ulp = std::ldexp(1.0, std::max(e - 11, -24));  // 10 mantissa bits; subnormals
  return std::copysign(std::floor(a / ulp) * ulp, v);
}

// One fp16 ulp at |v|: the error bound of a single store.
inline double halfUlp(double v) {
  int e = 0;
  std::frexp(std::max(std::abs(v), 1e-30), &e);
  return std::ldexp(1.0, std::max(e - 11, -24));
}

// ---- effects/motion_blur ----------------------------------------------------------------------

struct MotionBlurParams {
  double shutter = 0.5;
  int maxBlur = 32;
  int samples = 10;  // quality: low 6, medium 10, high 16, ultra 32
  double depthSoftness = 0.05;
  double nearPlane = 0.1, farPlane = 100.0;  // the perspective camera the depth is read with
  bool fastPath = true;  // false: the reference always weighs (to bound what the fast path skips)
};

inline constexpr int kMotionBlurTile = 8;

struct MotionBlurResult {
  ImageD output;
  std::vector<char> fragile;  // per pixel: the jitter sits at its wrap, fp32 may take other samples
  std::vector<double> tol;    // per pixel: the bound on |gpu - ref| of every channel
  int fragileCount = 0;
};

// fx_linear_depth for the GL perspective projection of (n, f): sky and NaN give f, the result
// is clamped to [0, f].
inline double linearDepth(double d, double n, double f) {
  if (!(d < 1.0)) return f;
  const double ndc = 2.0 * std::max(d, 0.0) - 1.0;
  const double z = 2.0 * n * f / (f + n - ndc * (f - n));
  return z < f ? std::max(z, 0.0) : f;
}

struct MotionBlurPack {
  int width = 0, height = 0;
  std::vector<std::array<double, 3>> texel;  // (h.x, h.y, z), GL order
  [[nodiscard]] const std::array<double, 3>& at(int x, int y) const {
    return texel[size_t(std::clamp(y, 0, height - 1)) * size_t(width) +
                 size_t(std::clamp(x, 0, width - 1))];
  }
};

// pack.glsl, in GL order: the half-vector velocity * shutter / 2 clamped to maxBlur (0 where not
// finite), and the linear depth.
inline MotionBlurPack motionBlurPack(const ImageD& velocity, const ImageD& depth,
                                     const MotionBlurParams& p) {
  MotionBlurPack pk{velocity.width, velocity.height, {}};
  pk.texel.resize(size_t(pk.width) * size_t(pk.height));
  for (int y = 0; y < pk.height; ++y)
    for (int x = 0; x < pk.width; ++x) {
      double vx = velocity.at(x, y, 0), vy = velocity.at(x, y, 1);
      if (!std::isfinite(vx) || !std::isfinite(vy)) vx = vy = 0.0;
      double hx = std::clamp(vx, -1e6, 1e6) * 0.5 * p.shutter;
      double hy = std::clamp(vy, -1e6, 1e6) * 0.5 * p.shutter;
      const double len = std::hypot(hx, hy);
      if (len > p.maxBlur) hx *= p.maxBlur / len, hy *= p.maxBlur / len;
      pk.texel[size_t(y) * size_t(pk.width) + size_t(x)] = {
          hx, hy, linearDepth(depth.at(x, y, 0), p.nearPlane, p.farPlane)};
    }
  return pk;
}

using MotionBlurTiles = std::vector<std::array<double, 3>>;  // (h, min |h|), GL order, tw x th

// The longer half-vector of the two (the held one on a tie), and the shorter of the minima.
inline std::array<double, 3> longer(const std::array<double, 3>& held,
                                    const std::array<double, 3>& v) {
  const bool take = v[0] * v[0] + v[1] * v[1] > held[0] * held[0] + held[1] * held[1];
  return {take ? v[0] : held[0], take ? v[1] : held[1], std::min(held[2], v[2])};
}

// tile_max.glsl then neighbour_max.glsl along x and along y, candidates in the shader's order.
inline MotionBlurTiles motionBlurNeighbourMax(const MotionBlurPack& pk, int maxBlur, int* twOut,
                                              int* thOut) {
  const int t = kMotionBlurTile;
  const int tw = std::max(1, pk.width / t), th = std::max(1, pk.height / t);
  MotionBlurTiles tiles(size_t(tw) * size_t(th), {0.0, 0.0, 0.0});
  for (int ty = 0; ty < th; ++ty)
    for (int tx = 0; tx < tw; ++tx) {
      const int x1 = std::min(tx == tw - 1 ? pk.width : tx * t + t, pk.width);
      const int y1 = std::min(ty == th - 1 ? pk.height : ty * t + t, pk.height);
      std::array<double, 3> best{0.0, 0.0, double(maxBlur)};
      for (int y = ty * t; y < y1; ++y)
        for (int x = tx * t; x < x1; ++x) {
          const auto& h = pk.at(x, y);
          best = longer(best, {h[0], h[1], std::hypot(h[0], h[1])});
        }
      tiles[size_t(ty) * size_t(tw) + size_t(tx)] = best;
    }
  const int reach = (maxBlur + t - 1) / t;
  auto pass = [&](const MotionBlurTiles& in, int dx, int dy) {
    MotionBlurTiles out(in.size());
    auto at = [&](int x, int y) {
      return in[size_t(std::clamp(y, 0, th - 1)) * size_t(tw) + size_t(std::clamp(x, 0, tw - 1))];
    };
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        std::array<double, 3> best = at(x, y);
        for (int i = 1; i <= reach; ++i) {
          best = longer(best, at(x - i * dx, y - i * dy));
          best = longer(best, at(x + i * dx, y + i * dy));
        }
        out[size_t(y) * size_t(tw) + size_t(x)] = best;
      }
    return out;
  };
  *twOut = tw;
  *thOut = th;
  return pass(pass(tiles, 1, 0), 0, 1);
}

inline bool finiteRgba(const ImageD& img, int x, int y) {
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(img.clamped(x, y, c))) return false;
  return true;
}

// The gather's weight of the sample at `s` (a pixel) for the pixel at `p`, at offset d.
inline double motionBlurWeight(const MotionBlurPack& pk, int px, int py, int sx, int sy, double d,
                               double softness) {
  const auto& a = pk.at(px, py);
  const auto& b = pk.at(sx, sy);
  const double scale = softness * std::max(std::min(a[2], b[2]), 1e-6);
  const double f = std::clamp(0.5 + (a[2] - b[2]) / scale, 0.0, 1.0);
  auto reaches = [](double dist, double r) { return std::clamp(1.0 + 2.0 * (r - dist), 0.0, 1.0); };
  return f * reaches(d, std::hypot(b[0], b[1])) + (1.0 - f) * reaches(d, std::hypot(a[0], a[1]));
}

// The whole effect on `color` (image order, as the tests hold images), `velocity` (pixels per
// frame, +y up: GL's direction) and `depth` (window depth in channel 0), both in image order as
// well. `frame` >= 0 animates the jitter as animated_noise does.
//
// Tolerance (per pixel, every channel). The GPU's jitter, interleaved gradient noise in fp32, is
// within about 1e-4 of fx::ref::ign's (tests/reference/noise.h: a few ulps of a dot product below
// 20, times 53), which moves a sample by at most 2 * 128 * 1e-4 / 6 < 5e-3 pixels (reach <= 128,
// n >= 6), and fp32 adds less than 1e-4 at these coordinates. So a sample within 0.01 pixel of a
// pixel border may land on either side: its possible change of contribution, over n, is added.
// Everywhere else a weight moves by at most 1e-2 (its slope in the offset is <= 2), which changes
// the result by 1e-2 times the largest |sample - centre|; fp32 sums add 1e-5 of the magnitudes.
// A jitter within 1e-3 of 0 or 1 may wrap to the other end on the GPU, which takes another set
// of samples: such pixels are fragile and not compared.
inline MotionBlurResult motionBlur(const ImageD& color, const ImageD& velocity, const ImageD& depth,
                                   const MotionBlurParams& p, int frame = -1) {
  const ImageD c = flipY(color);
  const MotionBlurPack pk = motionBlurPack(flipY(velocity), flipY(depth), p);
  int tw = 0, th = 0;
  const MotionBlurTiles near = motionBlurNeighbourMax(pk, p.maxBlur, &tw, &th);
  const int w = c.width, h = c.height, n = p.samples;
  MotionBlurResult r;
  r.output = c;
  r.fragile.assign(size_t(w) * size_t(h), 0);
  r.tol.assign(size_t(w) * size_t(h), 0.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t k = size_t(y) * size_t(w) + size_t(x);
      const auto& vmax = near[size_t(std::min(y / kMotionBlurTile, th - 1)) * size_t(tw) +
                              size_t(std::min(x / kMotionBlurTile, tw - 1))];
      const double reach = std::hypot(vmax[0], vmax[1]);
      if (reach < 0.5 || !finiteRgba(c, x, y)) continue;
      const auto& px = pk.at(x, y);
      const double rx = std::hypot(px[0], px[1]);
      const std::array<double, 3> vown =
          rx >= 0.5 ? std::array<double, 3>{px[0] * reach / rx, px[1] * reach / rx, 0.0} : vmax;
      const bool fast = p.fastPath && vmax[2] >= reach - 0.5;
      const double j = frame >= 0 ? ignFrame(x, y, frame) : ign(float(x), float(y));
      if (j < 1e-3 || j > 1.0 - 1e-3) r.fragile[k] = 1, ++r.fragileCount;
      // The contribution w * (sample - centre) of the sample at pixel (sx, sy), channel ch.
      auto contrib = [&](int sx, int sy, double d, int ch) {
        if (!finiteRgba(c, sx, sy)) return 0.0;
        const double wt = fast ? 1.0 : motionBlurWeight(pk, x, y, sx, sy, d, p.depthSoftness);
        return wt * (c.clamped(sx, sy, ch) - c.at(x, y, ch));
      };
      std::array<double, 4> acc{};
      double flips = 0.0, maxDev = 0.0, mag = 0.0;
      for (int i = 0; i < n; ++i) {
        const double t = -1.0 + 2.0 * (i + j) / n;
        const auto& dir = (i & 1) == 1 ? vown : vmax;
        const double sx = x + 0.5 + t * dir[0], sy = y + 0.5 + t * dir[1];
        const int ix = int(std::floor(sx)), iy = int(std::floor(sy));
        const double d = std::abs(t) * reach;
        for (int ch = 0; ch < 4; ++ch) {
          const double main = contrib(ix, iy, d, ch);
          acc[size_t(ch)] += main;
          for (double ex : {-0.01, 0.01})
            for (double ey : {-0.01, 0.01}) {
              const int ax = int(std::floor(sx + ex)), ay = int(std::floor(sy + ey));
              if (ax != ix || ay != iy)
                flips = std::max(flips, std::abs(contrib(ax, ay, d, ch) - main));
            }
          if (finiteRgba(c, ix, iy)) {
            maxDev = std::max(maxDev, std::abs(c.clamped(ix, iy, ch) - c.at(x, y, ch)));
            mag = std::max(mag, std::abs(c.clamped(ix, iy, ch)));
          }
        }
        r.tol[k] += flips / n;
        flips = 0.0;
      }
      for (int ch = 0; ch < 4; ++ch) r.output.at(x, y, ch) = c.at(x, y, ch) + acc[size_t(ch)] / n;
      for (int ch = 0; ch < 4; ++ch) mag = std::max(mag, std::abs(c.at(x, y, ch)));
      r.tol[k] += 1e-2 * maxDev + 1e-5 * (mag + maxDev);
    }
  return flipResultY(r);
}

}  // namespace fx::ref
