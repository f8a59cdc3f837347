// Double-precision CPU reference of the watercolour effect (effects/watercolour): kuwahara's
// reference for the abstraction (the effect borrows its shaders), then the wobble and pigment
// passes with the value noise of effects/watercolour/paper.glsl. The wobble and pigment stages
// take their input as given, so a test can hand them the GPU's own previous stage and bound
// each stage's fp32 error alone; every stage returns a per-pixel bound (`tol`) and marks the
// pixels where fp32 may rightly decide otherwise (`fragile`). The noise is anchored at GL's
// pixel (0, 0), the bottom-left: the stages work in GL order (watercolourGl), flipped at the end.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tests/reference/blur.h"
#include "tests/reference/kuwahara.h"
#include "tests/reference/noise.h"

namespace fx::ref {

struct WatercolourParams {
  KuwaharaParams abstraction;  // method, radius, sectors, sharpness, smoothing
  double wobble = 2.5, wobbleScale = 32.0;
  double edgeDarkening = 3.0, granulation = 0.1, flow = 0.35, flowScale = 96.0;
  double paper = 0.25, paperScale = 2.5;
};

// A stage's result, in the order of its input, and its fp32 bound.
struct StageResult {
  ImageD output;
  std::vector<char> fragile;
  std::vector<double> tol;  // per pixel, for every channel
  int fragileCount = 0;
};

namespace watercolour_detail {

inline constexpr double kU = 1.0 / 16777216.0;  // 2^-24

inline double lattice(int64_t ix, int64_t iy, uint32_t seed) {
  return hashToFloat(pcg3d({uint32_t(ix), uint32_t(iy), seed})[0]);
}

inline double valueNoise(double px, double py, uint32_t seed) {
  const double ix = std::floor(px), iy = std::floor(py), fx = px - ix, fy = py - iy;
  auto fade = [](double f) { return f * f * f * (f * (f * 6.0 - 15.0) + 10.0); };
  const double tx = fade(fx), ty = fade(fy);
  const auto i = int64_t(ix), j = int64_t(iy);
  const double a = lattice(i, j, seed), b = lattice(i + 1, j, seed);
  const double c = lattice(i, j + 1, seed), d = lattice(i + 1, j + 1, seed);
  const double lo = a + (b - a) * tx, hi = c + (d - c) * tx;
  return lo + (hi - lo) * ty;
}

// wc_pixel_fbm at GL pixel (x, y).
inline double pixelFbm(int x, int y, double scale, int octaves, uint32_t stream) {
  double px = (x + 0.5) / scale, py = (y + 0.5) / scale, sum = 0, amp = 1, norm = 0;
  for (int k = 0; k < octaves; ++k) {
    sum += amp * valueNoise(px, py, stream * 16u + uint32_t(k));
    norm += amp;
    px *= 2.0;
    py *= 2.0;
    amp *= 0.5;
  }
  return sum / norm;
}

// The fp32 error of wc_pixel_fbm at GL pixel (x, y): the argument (x + 0.5) / scale is rounded
// once (relative u; the doublings are exact), so octave k's lattice position is off by
// u 2^k |p|; the quintic fade's slope is at most 15/8 per lattice unit and the lattice values
// differ by less than 1, so the octave moves by 2 u 2^k |p|, which its amplitude 2^-k scales
// back to 2 u |p|; the fade and the three mixes round by about 10 u. Over the octaves, divided
// by the amplitudes' sum (>= 1): octaves (2 u |p| + 10 u).
inline double fbmError(int x, int y, double scale, int octaves) {
  const double p = (std::max(std::abs(x), std::abs(y)) + 1.0) / scale;
  return octaves * (2.0 * kU * p + 10.0 * kU);
}

inline bool finiteRgba(const ImageD& in, int x, int y) {
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(in.clamped(x, y, c))) return false;
  return true;
}

inline bool finiteRgbAt(const ImageD& in, int x, int y) {
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(in.clamped(x, y, c))) return false;
  return true;
}

inline StageResult blank(const ImageD& in) {
  StageResult r;
  r.output = in;
  r.fragile.assign(size_t(in.width) * size_t(in.height), 0);
  r.tol.assign(r.fragile.size(), 0.0);
  return r;
}

}  // namespace watercolour_detail

// wobble.glsl in GL order. Bound: the offset w (2 n - 1) is off by 2 w dn + 2 u w per axis (dn
// the noise's bound above), the read position by that plus u |position|; the bilinear result
// moves by at most the position error times the largest difference D between neighbouring taps
// per axis, and rounds by 4 u of the largest tap M: 2 (2 dpos D + 4 u M), a factor 2 for fused
// arithmetic. A read position within 2 dpos of a texel line may pick the other texel block in
// fp32: that is continuous unless one of the blocks holds a non-finite texel (then the pixel
// keeps its own value in one and not the other), so only those pixels are fragile.
inline StageResult wobbleGl(const ImageD& in, const WatercolourParams& p) {
  namespace d = watercolour_detail;
  StageResult r = d::blank(in);
  if (p.wobble == 0.0) return r;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      if (!d::finiteRgba(in, x, y)) continue;
      const double nx = d::pixelFbm(x, y, p.wobbleScale, 2, 1u);
      const double ny = d::pixelFbm(x, y, p.wobbleScale, 2, 2u);
      const double ax = x + p.wobble * (2.0 * nx - 1.0), ay = y + p.wobble * (2.0 * ny - 1.0);
      const double bx = std::floor(ax), by = std::floor(ay), fx = ax - bx, fy = ay - by;
      const int i = int(bx), j = int(by);
      std::array<double, 4> v{};
      double most = 0, step = 0;
      for (int c = 0; c < 4; ++c) {
        const double a = in.clamped(i, j, c), b = in.clamped(i + 1, j, c);
        const double e = in.clamped(i, j + 1, c), f = in.clamped(i + 1, j + 1, c);
        const double lo = a + (b - a) * fx, hi = e + (f - e) * fx;
        v[size_t(c)] = lo + (hi - lo) * fy;
        most = std::max({most, std::abs(a), std::abs(b), std::abs(e), std::abs(f)});
        step = std::max({step, std::abs(b - a), std::abs(f - e), std::abs(e - a), std::abs(f - b)});
      }
      bool finite = true;
      for (double c : v) finite = finite && std::isfinite(c);
      const size_t id = size_t(y) * size_t(in.width) + size_t(x);
      const double dn = d::fbmError(x, y, p.wobbleScale, 2);
      const double dpos =
          2.0 * p.wobble * dn + 2.0 * d::kU * p.wobble + d::kU * (std::max(x, y) + p.wobble + 1);
      if (finite) {
        for (int c = 0; c < 4; ++c) r.output.at(x, y, c) = v[size_t(c)];
        r.tol[id] = 2.0 * (2.0 * dpos * step + 4.0 * d::kU * most);
      }
      const double edgeX = std::min(fx, 1.0 - fx), edgeY = std::min(fy, 1.0 - fy);
      bool nearBad = false;
      for (int dy = -1; dy <= 2; ++dy)
        for (int dx = -1; dx <= 2; ++dx) nearBad = nearBad || !d::finiteRgba(in, i + dx, j + dy);
      r.fragile[id] = nearBad && std::min(edgeX, edgeY) <= 2.0 * dpos;
      r.fragileCount += r.fragile[id];
    }
  return r;
}

// pigment.glsl in GL order. Bound: the gradient of values in [0, 1] is a norm of sums of six
// terms, off by <= 16 u; the noises by fbmError; so d by edge_darkening 16 u + 2 (granulation
// dn1 + flow dn3 + paper dn2) + 8 u for its sum. The colour C (1 - (1 - x)(d - 1)) moves by
// |C| (1 - x) times that (1 - x <= 1, the clamp of d is continuous) and rounds by 6 u |C| (1 +
// |d - 1|) <= 12 u |C|: 2 |C| (dd + 12 u), a factor 2 for fused arithmetic.
inline StageResult pigmentGl(const ImageD& in, const WatercolourParams& p) {
  namespace d = watercolour_detail;
  StageResult r = d::blank(in);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      if (!d::finiteRgbAt(in, x, y)) continue;
      std::array<double, 3> centre{};
      for (int c = 0; c < 3; ++c) centre[size_t(c)] = std::clamp(in.at(x, y, c), 0.0, 1.0);
      double g2 = 0;
      for (int c = 0; c < 3; ++c) {
        double t[9];
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            t[(dy + 1) * 3 + dx + 1] = d::finiteRgbAt(in, x + dx, y + dy)
                                           ? std::clamp(in.clamped(x + dx, y + dy, c), 0.0, 1.0)
                                           : centre[size_t(c)];
        const double gx = 0.25 * ((t[2] - t[0]) + 2.0 * (t[5] - t[3]) + (t[8] - t[6]));
        const double gy = 0.25 * ((t[6] - t[0]) + 2.0 * (t[7] - t[1]) + (t[8] - t[2]));
        g2 += gx * gx + gy * gy;
      }
      double dens = 1.0 + p.edgeDarkening * std::sqrt(g2 / 3.0);
      dens += p.granulation * (2.0 * d::pixelFbm(x, y, 1.5, 1, 3u) - 1.0);
      dens += p.flow * (2.0 * d::pixelFbm(x, y, p.flowScale, 3, 4u) - 1.0);
      dens += p.paper * (2.0 * d::pixelFbm(x, y, p.paperScale, 2, 5u) - 1.0);
      dens = std::clamp(dens, 0.0, 2.0);
      double most = 0;
      for (int c = 0; c < 3; ++c) {
        const double v = in.at(x, y, c);
        r.output.at(x, y, c) = v * (1.0 - (1.0 - centre[size_t(c)]) * (dens - 1.0));
        most = std::max(most, std::abs(v));
      }
      const double dd = p.edgeDarkening * 16.0 * d::kU +
                        2.0 * (p.granulation * d::fbmError(x, y, 1.5, 1) +
                               p.flow * d::fbmError(x, y, p.flowScale, 3) +
                               p.paper * d::fbmError(x, y, p.paperScale, 2)) +
                        8.0 * d::kU;
      r.tol[size_t(y) * size_t(in.width) + size_t(x)] = 2.0 * most * (dd + 12.0 * d::kU);
    }
  return r;
}

// A stage in image order (top row first), as tests compare it.
template <class Stage>
StageResult inImageOrder(const ImageD& in, const WatercolourParams& p, Stage&& stage) {
  return flipResultY(stage(flipY(in), p));
}

inline StageResult wobble(const ImageD& in, const WatercolourParams& p) {
  return inImageOrder(in, p, wobbleGl);
}
inline StageResult pigment(const ImageD& in, const WatercolourParams& p) {
  return inImageOrder(in, p, pigmentGl);
}

// The whole effect in double precision (no bounds): for pictures and sanity checks.
inline ImageD watercolour(const ImageD& in, const WatercolourParams& p) {
  return pigment(wobble(kuwahara(in, p.abstraction).output, p).output, p).output;
}

}  // namespace fx::ref
