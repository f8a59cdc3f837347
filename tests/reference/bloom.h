// Double-precision CPU reference of effects/bloom, pass by pass. The pyramid is anchored at GL
// texel (0, 0), so the work happens in GL row order (flipY) and the result is flipped back.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/reference/blur.h"

namespace fx::ref {

// The pyramid's filters: Jimenez's 13-tap down and 3x3 tent up (quality exact and fast), Bjorge's
// dual Kawase 5-tap down and 8-tap up (dual_kawase), or a plain 2x2 mean down and the tent up
// (box).
enum class BloomPath { jimenez, dualKawase, box };

struct BloomParams {
  double threshold = 1.0, knee = 0.5, intensity = 0.5;
  int levels = 5;
  BloomPath path = BloomPath::jimenez;
};

struct BloomResult {
  ImageD output;               // image order, like the GPU readback
  ImageD bright;               // GL order, as stored
  std::vector<ImageD> down;    // GL order, down[0] is half size
  std::vector<ImageD> up;      // GL order, up[levels-1] is full size
  double largestStored = 0.0;  // max |value| written to any intermediate: fp16 error scale
};

// Non-finite -> 0, else clamped to [0, 65504] (the largest fp16).
inline double bloomSanitize(double v) {
  return std::isfinite(v) ? std::clamp(v, 0.0, 65504.0) : 0.0;
}

inline double bloomLuma(const double* c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

// Soft-knee threshold with the shader's constants (eps 1e-5).
inline void bloomExtract(const double* in, double threshold, double knee, double* out) {
  double c[3];
  for (int k = 0; k < 3; ++k) c[k] = bloomSanitize(in[k]);
  const double br = std::max({c[0], c[1], c[2]});
  const double kn = threshold * knee;
  double soft = std::clamp(br - threshold + kn, 0.0, 2.0 * kn);
  soft = soft * soft / (4.0 * kn + 1e-5);
  const double contribution = std::max(soft, br - threshold) / std::max(br, 1e-5);
  for (int k = 0; k < 3; ++k) out[k] = c[k] * contribution;
  out[3] = 0.0;
}

// How a GPU's bilinear filter turns a tap's fraction (in [0, 1)) into its weight. nullptr: the
// exact path's texel math. bloomExactFilter: exact weights (fp32 filtering, llvmpipe), which in
// exact arithmetic is the exact path again, so it checks the fast path's tap placement.
// bloomTruncatedFilter8: a pessimistic model of 8 fractional weight bits (NVIDIA, the Direct3D
// minimum): the tap lands a hair low and the fraction truncates, one full 1/256 step off even
// where the exact fraction (1/2) is on the grid. Which one NVIDIA does is not known
// (docs/gl-notes.md, "Bilinear filtering drifts").
using BloomFilter = double (*)(double);
inline double bloomExactFilter(double f) { return f; }
inline double bloomTruncatedFilter8(double f) {
  return std::max(0.0, std::ceil(f * 256.0) - 1.0) / 256.0;
}
// The optimistic model: the tap lands where the shader puts it and the fraction rounds to the
// nearest 1/256, so 1/2 is exact and the tent's fractions are off by at most 1/512.
inline double bloomRoundedFilter8(double f) { return std::round(f * 256.0) / 256.0; }

// A clamp-to-edge bilinear tap of `in` at texel coordinate (x, y), texel j's centre at j + 0.5.
inline double bloomBilinear(const ImageD& in, double x, double y, int c, BloomFilter filter) {
  const double fx = x - 0.5, fy = y - 0.5;
  const int ix = int(std::floor(fx)), iy = int(std::floor(fy));
  const double tx = filter(fx - ix), ty = filter(fy - iy);
  auto t = [&](int dx, int dy) { return in.clamped(ix + dx, iy + dy, c); };
  return (1 - ty) * ((1 - tx) * t(0, 0) + tx * t(1, 0)) + ty * ((1 - tx) * t(0, 1) + tx * t(1, 1));
}

// Jimenez 2014 13-tap downsample; texel q covers the 2x2 block at 2q of `in`. Sizes halve with
// floor, at least 1 (the compiler's size rule). With a filter, each 2x2 mean is the fast path's
// bilinear tap at the block's shared corner instead.
inline ImageD bloomDown(const ImageD& in, bool karis, BloomFilter filter = nullptr) {
  ImageD out(std::max(1, in.width / 2), std::max(1, in.height / 2));
  auto box = [&](int x, int y, int c) {
    if (filter) return bloomBilinear(in, x + 1, y + 1, c, filter);
    return 0.25 * (in.clamped(x, y, c) + in.clamped(x + 1, y, c) + in.clamped(x, y + 1, c) +
                   in.clamped(x + 1, y + 1, c));
  };
  for (int qy = 0; qy < out.height; ++qy)
    for (int qx = 0; qx < out.width; ++qx) {
      const int cx = 2 * qx, cy = 2 * qy;
      double g[5][4];
      for (int c = 0; c < 4; ++c) {
        auto b = [&](int dx, int dy) { return box(cx + dx, cy + dy, c); };
        g[0][c] = 0.25 * (b(-1, -1) + b(1, -1) + b(-1, 1) + b(1, 1));
        g[1][c] = 0.25 * (b(-2, -2) + b(0, -2) + b(-2, 0) + b(0, 0));
        g[2][c] = 0.25 * (b(0, -2) + b(2, -2) + b(0, 0) + b(2, 0));
        g[3][c] = 0.25 * (b(-2, 0) + b(0, 0) + b(-2, 2) + b(0, 2));
        g[4][c] = 0.25 * (b(0, 0) + b(2, 0) + b(0, 2) + b(2, 2));
      }
      double w[5] = {0.5, 0.125, 0.125, 0.125, 0.125};
      if (karis)
        for (int t = 0; t < 5; ++t) w[t] /= 1.0 + bloomLuma(g[t]);
      const double wsum = w[0] + w[1] + w[2] + w[3] + w[4];
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        for (int t = 0; t < 5; ++t) s += w[t] * g[t][c];
        out.at(qx, qy, c) = s / wsum;
      }
    }
  return out;
}

// The fast path's tent along one axis: 2 bilinear taps at coarse texel coordinates pos[] with
// weights w[] (derivation in effects/bloom/up.glsl).
inline void bloomTentAxis(int p, double* pos, double* w) {
  const double k = p / 2;
  if (p % 2 == 0) {
    pos[0] = k - 2.0 / 3.0, pos[1] = k + 0.8, w[0] = 0.375, w[1] = 0.625;
  } else {
    pos[0] = k + 0.2, pos[1] = k + 5.0 / 3.0, w[0] = 0.625, w[1] = 0.375;
  }
}

inline double bloomTentFast(const ImageD& coarse, int px, int py, int c, BloomFilter filter) {
  double x[2], wx[2], y[2], wy[2];
  bloomTentAxis(px, x, wx);
  bloomTentAxis(py, y, wy);
  double s = 0.0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) s += wx[i] * wy[j] * bloomBilinear(coarse, x[i], y[j], c, filter);
  return s;
}

// Up: fine pixel p sits at coarse coordinate (p + 0.5) / 2; taps one coarse texel away along
// the axes weigh 1, at the four half-texel diagonals 2, sum / 12.
inline double bloomDualKawaseUpAt(const ImageD& coarse, int px, int py, int c, BloomFilter filter) {
  const double x = (px + 0.5) / 2, y = (py + 0.5) / 2;
  const double ox[8] = {-1, 1, 0, 0, -0.5, 0.5, -0.5, 0.5},
               oy[8] = {0, 0, -1, 1, -0.5, -0.5, 0.5, 0.5};
  double s = 0.0;
  for (int k = 0; k < 8; ++k)
    s += (k < 4 ? 1.0 : 2.0) * bloomBilinear(coarse, x + ox[k], y + oy[k], c, filter);
  return s / 12.0;
}

// Tent upsample of `coarse` to `fine`'s size, plus `fine` unless addFine is false; clamped to
// 65504 like the shader. With a filter, the tent is the fast path's 4 bilinear taps.
inline ImageD bloomUp(const ImageD& coarse, const ImageD& fine, bool addFine,
                      BloomFilter filter = nullptr, bool dualKawase = false) {
  ImageD out(fine.width, fine.height);
  // Fine pixel p is at coarse coordinate (p - 0.5) / 2: i0 = floor((p - 1) / 2), fraction 0.75
  // for even p and 0.25 for odd p; the tent (L(x-1) + 2 L(x) + L(x+1)) / 4 of the bilinear L.
  auto weights = [](int p, double* w) {
    const double f = (p % 2 == 0) ? 0.75 : 0.25;
    w[0] = (1 - f) / 4, w[1] = (2 - f) / 4, w[2] = (1 + f) / 4, w[3] = f / 4;
  };
  for (int py = 0; py < fine.height; ++py)
    for (int px = 0; px < fine.width; ++px) {
      const int x0 = int(std::floor((px - 1) / 2.0)), y0 = int(std::floor((py - 1) / 2.0));
      double wx[4], wy[4];
      weights(px, wx);
      weights(py, wy);
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        if (dualKawase)
          s = bloomDualKawaseUpAt(coarse, px, py, c, filter ? filter : bloomExactFilter);
        else if (filter)
          s = bloomTentFast(coarse, px, py, c, filter);
        else
          for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
              s += wx[i] * wy[j] * coarse.clamped(x0 + i - 1, y0 + j - 1, c);
        if (addFine) s += fine.at(px, py, c);
        out.at(px, py, c) = std::min(s, 65504.0);
      }
    }
  return out;
}

// Dual Kawase (Bjorge, "Bandwidth-Efficient Rendering", SIGGRAPH 2015), in texel units of the
// level read (centre of texel j at j + 0.5). Down: output q's centre is the corner 2q + 1 its
// 2x2 block shares; one tap there weighs 4, four at the diagonal corners (+-1, +-1) weigh 1,
// each tap a bilinear read (a 2x2 mean at a corner), sum / 8. The Karis average of the first
// step weighs each tap by 1 / (1 + luma) as the 13-tap path weighs its groups.
inline ImageD bloomDualKawaseDown(const ImageD& in, bool karis, BloomFilter filter) {
  ImageD out(std::max(1, in.width / 2), std::max(1, in.height / 2));
  const double dx[5] = {0, -1, 1, -1, 1}, dy[5] = {0, -1, -1, 1, 1};
  for (int qy = 0; qy < out.height; ++qy)
    for (int qx = 0; qx < out.width; ++qx) {
      double t[5][4], w[5] = {4, 1, 1, 1, 1};
      for (int k = 0; k < 5; ++k)
        for (int c = 0; c < 4; ++c)
          t[k][c] = bloomBilinear(in, 2 * qx + 1 + dx[k], 2 * qy + 1 + dy[k], c, filter);
      if (karis)
        for (int k = 0; k < 5; ++k) w[k] /= 1.0 + bloomLuma(t[k]);
      const double wsum = w[0] + w[1] + w[2] + w[3] + w[4];
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        for (int k = 0; k < 5; ++k) s += w[k] * t[k][c];
        out.at(qx, qy, c) = s / wsum;
      }
    }
  return out;
}

// The plain 2x2 mean: output q is the mean of input texels 2q .. 2q + 1 (clamped), no Karis
// average (a single tap has nothing to weigh against).
inline ImageD bloomBoxDown(const ImageD& in) {
  ImageD out(std::max(1, in.width / 2), std::max(1, in.height / 2));
  for (int qy = 0; qy < out.height; ++qy)
    for (int qx = 0; qx < out.width; ++qx)
      for (int c = 0; c < 4; ++c)
        out.at(qx, qy, c) =
            0.25 * (in.clamped(2 * qx, 2 * qy, c) + in.clamped(2 * qx + 1, 2 * qy, c) +
                    in.clamped(2 * qx, 2 * qy + 1, c) + in.clamped(2 * qx + 1, 2 * qy + 1, c));
  return out;
}

// The whole effect. fp16: every intermediate (bright, down[], up[]) truncates to rgba16f; the
// combine writes the chain output, whose format the caller applies. Parameters go through float
// like the GPU's uniforms. `filter` models the fast path's and dual Kawase's bilinear reads (see
// BloomFilter); nullptr is exact. The box path's tent is the exact one.
inline BloomResult bloom(const ImageD& input, BloomParams p, bool fp16 = false,
                         BloomFilter filter = nullptr) {
  const double threshold = float(p.threshold), knee = float(p.knee);
  const double intensity = float(p.intensity);
  BloomResult r;
  const ImageD in = flipY(input);
  r.bright = ImageD(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      bloomExtract(&in.rgba[(size_t(y) * size_t(in.width) + size_t(x)) * 4], threshold, knee,
                   &r.bright.at(x, y, 0));
  auto keep = [&](ImageD img) {
    img = store(std::move(img), fp16);
    r.largestStored = std::max(r.largestStored, maxAbs(img));
    return img;
  };
  r.bright = keep(r.bright);
  const int n = p.levels;
  const bool dk = p.path == BloomPath::dualKawase;
  for (int i = 0; i < n; ++i) {
    const ImageD& src = i == 0 ? r.bright : r.down.back();
    if (dk)
      r.down.push_back(keep(bloomDualKawaseDown(src, i == 0, filter ? filter : bloomExactFilter)));
    else if (p.path == BloomPath::box)
      r.down.push_back(keep(bloomBoxDown(src)));
    else
      r.down.push_back(keep(bloomDown(src, i == 0, filter)));
  }
  for (int i = 0; i < n; ++i) {
    const ImageD& coarse = i == 0 ? r.down[size_t(n - 1)] : r.up.back();
    const int f = n - 2 - i;
    const ImageD& fine = f >= 0 ? r.down[size_t(f)] : r.bright;
    r.up.push_back(
        keep(bloomUp(coarse, fine, i < n - 1, p.path == BloomPath::box ? nullptr : filter, dk)));
  }
  const ImageD& b = r.up.back();
  ImageD out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = in.at(x, y, c) + intensity / n * b.at(x, y, c);
      out.at(x, y, 3) = in.at(x, y, 3);
    }
  r.output = flipY(out);
  return r;
}

}  // namespace fx::ref
