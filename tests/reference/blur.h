// Double-precision CPU references of gaussian_blur and box_blur, and the small image toolkit
// the bloom, frost and pixelate references share: a double RGBA image, clamp-to-edge reads,
// row flips between image order (top row first) and GL order (bottom row first), and fp16
// round-toward-zero stores (docs/gl-notes.md, "fp16 stores round toward zero").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "engine/core/image.h"

namespace fx::ref {

struct ImageD {
  int width = 0, height = 0;
  std::vector<double> rgba;  // width * height * 4, row-major

  ImageD() = default;
  ImageD(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0.0) {}

  [[nodiscard]] double& at(int x, int y, int c) {
    return rgba[(size_t(y) * size_t(width) + size_t(x)) * 4 + size_t(c)];
  }
  [[nodiscard]] double at(int x, int y, int c) const {
    return rgba[(size_t(y) * size_t(width) + size_t(x)) * 4 + size_t(c)];
  }
  // GL_CLAMP_TO_EDGE / fx_fetch: reads outside repeat the border.
  [[nodiscard]] double clamped(int x, int y, int c) const {
    return at(std::clamp(x, 0, width - 1), std::clamp(y, 0, height - 1), c);
  }
};

inline ImageD toDouble(const Image& img) {
  ImageD out(img.width, img.height);
  for (size_t k = 0; k < img.rgba.size(); ++k) out.rgba[k] = double(img.rgba[k]);
  return out;
}

// Image order <-> GL order. Effects that anchor work at texel (0, 0) (pyramids, noise lookups)
// are referenced in GL order: the GPU's row 0 is the image's last row.
inline ImageD flipY(const ImageD& in) {
  ImageD out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 4; ++c) out.at(x, in.height - 1 - y, c) = in.at(x, y, c);
  return out;
}

// An image read back from the GPU (image order) as the GL-order double image the references of
// those effects work in.
inline ImageD toGlOrder(const Image& img) { return flipY(toDouble(img)); }

// The largest |a - b| over every channel of two images of one size.
inline double maxAbsDiff(const ImageD& a, const ImageD& b) {
  double worst = 0.0;
  for (size_t k = 0; k < a.rgba.size(); ++k)
    worst = std::max(worst, std::abs(a.rgba[k] - b.rgba[k]));
  return worst;
}

// A result worked out in GL row order (bottom row first), with per-pixel `fragile` and `tol`
// alongside its `output`, in image order (top row first): what tests compare against.
template <class Result>
Result flipResultY(const Result& gl) {
  Result r = gl;
  r.output = flipY(gl.output);
  const int w = gl.output.width, h = gl.output.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t to = size_t(y) * size_t(w) + size_t(x);
      const size_t from = size_t(h - 1 - y) * size_t(w) + size_t(x);
      r.fragile[to] = gl.fragile[from];
      r.tol[to] = gl.tol[from];
    }
  return r;
}

// fp16 with round toward zero: keep 11 significant bits (fewer below 2^-14, where the spacing
// is 2^-24), truncating. Finite values above the largest half, 65504, truncate to it, as IEEE
// round-toward-zero overflow does; NaN and Inf stay.
inline double fp16rtz(double x) {
  if (!std::isfinite(x) || x == 0.0) return x;
  const double a = std::abs(x);
  if (a >= 65504.0) return std::copysign(65504.0, x);
  int e = 0;
  std::frexp(a, &e);  // a = m * 2^e, m in [0.5, 1)
  const double quantum = std::ldexp(1.0, std::max(e - 11, -24));
  return std::copysign(std::floor(a / quantum) * quantum, x);
}

// A pass's store: fp32 targets are treated as exact (their rounding is inside the tolerances),
// fp16 ones truncate.
inline ImageD store(ImageD img, bool fp16) {
  if (fp16)
    for (double& v : img.rgba) v = fp16rtz(v);
  return img;
}

// The largest |value| of an image, NaN ignored: the scale fp16 tolerances are relative to.
inline double maxAbs(const ImageD& img) {
  double m = 0.0;
  for (double v : img.rgba)
    if (std::abs(v) > m) m = std::abs(v);
  return m;
}

// ---- gaussian_blur ----------------------------------------------------------------------------

// w[k] = exp(-k^2 / (2 sigma^2)) for k = 0..r, r = min(63, ceil(3 sigma)), normalised so that
// w[0] + 2 sum w[1..r] = 1. At sigma <= 1e-3 the side weights underflow: identity.
inline std::vector<double> gaussianWeights(double sigma) {
  if (!(sigma > 1e-3)) return {1.0};
  const int r = int(std::min(63.0, std::ceil(3.0 * sigma)));
  std::vector<double> w(size_t(r) + 1);
  double sum = 0.0;
  for (int k = 0; k <= r; ++k) {
    w[size_t(k)] = std::exp(-0.5 * k * k / (sigma * sigma));
    sum += (k == 0 ? 1.0 : 2.0) * w[size_t(k)];
  }
  for (double& v : w) v /= sum;
  return w;
}

// One direction of the separable blur, clamp-to-edge.
inline ImageD gaussian1d(const ImageD& in, const std::vector<double>& w, int dx, int dy) {
  ImageD out(in.width, in.height);
  const int r = int(w.size()) - 1;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 4; ++c) {
        double s = w[0] * in.at(x, y, c);
        for (int k = 1; k <= r; ++k)
          s += w[size_t(k)] *
               (in.clamped(x - k * dx, y - k * dy, c) + in.clamped(x + k * dx, y + k * dy, c));
        out.at(x, y, c) = s;
      }
  return out;
}

// gaussian_blur: h then v. fp16: the h pass's rgba16f store truncates (the v pass writes the
// chain output, whose format the caller applies).
inline ImageD gaussianBlur(const ImageD& in, double sigma, bool fp16 = false) {
  const std::vector<double> w = gaussianWeights(sigma);
  return gaussian1d(store(gaussian1d(in, w, 1, 0), fp16), w, 0, 1);
}

// gaussian_blur's quality settings (docs/effects/gaussian_blur.md). truncation 4sigma: radius
// min(63, ceil(4 sigma)), computed like the shader from sigma as a float uniform, weights
// exp(-k^2 / (2 sigma^2)) renormalised to sum 1. sigma <= 1e-3 stays the identity.
inline std::vector<double> gaussianWeights4(double sigma) {
  if (!(sigma > 1e-3)) return {1.0};
  const float s = float(sigma);
  const int r = std::min(63, int(std::ceil(4.0f * s)));
  std::vector<double> w(size_t(r) + 1);
  double sum = 0.0;
  for (int k = 0; k <= r; ++k) {
    w[size_t(k)] = std::exp(-0.5 * k * k / (double(s) * double(s)));
    sum += (k == 0 ? 1.0 : 2.0) * w[size_t(k)];
  }
  for (double& v : w) v /= sum;
  return w;
}

// How a bilinear fetch turns its fraction f in [0, 1) into the weight of the second texel (the
// bloom reference's filter models, tests/reference/bloom.h, have the same shape).
using TapFilter = double (*)(double);
inline double exactTapFilter(double f) { return f; }
// 8 fractional bits, rounded to nearest (NVIDIA keeps 8, the Direct3D minimum; how it rounds is
// not known, docs/gl-notes.md): the optimistic hardware model.
inline double roundedTapFilter8(double f) { return std::round(f * 256.0) / 256.0; }

// One direction with linear taps: the centre tap, then per side the pairs (k, k + 1) as one
// bilinear read at offset o = k + w[k+1] / (w[k] + w[k+1]) with weight w[k] + w[k+1] (the last
// tap of an odd radius pairs with weight 0). A read between texels a and a + 1 is
// (1 - f') x[a] + f' x[a + 1] with f' = filter(f), each texel clamped to the edge. With the
// exact filter this is gaussian1d again; with a quantising one it is what hardware does.
inline ImageD gaussianLinear1d(const ImageD& in, const std::vector<double>& w, int dx, int dy,
                               TapFilter filter) {
  ImageD out(in.width, in.height);
  const int r = int(w.size()) - 1;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 4; ++c) {
        double s = w[0] * in.at(x, y, c), wsum = w[0];
        for (int k = 1; k <= r; k += 2) {
          const double w1 = w[size_t(k)], w2 = k < r ? w[size_t(k) + 1] : 0.0;
          const double f = w2 / (w1 + w2);  // the exact fraction past texel k
          const double pos = filter(f), neg = filter(1 - f);
          auto tap = [&](int d) { return in.clamped(x + d * dx, y + d * dy, c); };
          // Positive side: between k (weight 1 - f) and k + 1 (f). Negative side: the fetch is
          // between -(k + 1) and -k at fraction 1 - f, the weight of -k.
          s += (w1 + w2) * ((1 - pos) * tap(k) + pos * tap(k + 1));
          s += (w1 + w2) * (neg * tap(-k) + (1 - neg) * tap(-k - 1));
          wsum += 2 * (w1 + w2);
        }
        out.at(x, y, c) = s / wsum;
      }
  return out;
}

struct GaussianQuality {
  bool linear = false;         // taps: linear
  bool fourSigma = false;      // truncation: 4sigma
  bool half = false;           // resolution: half
  TapFilter filter = nullptr;  // for linear taps: nullptr is the exact filter
};

// resolution half, down: texel q is the mean of the 2x2 block at 2q, clamped; sizes halve with
// floor, at least 1 (the format's size rule).
inline ImageD gaussianHalfDown(const ImageD& in) {
  ImageD out(std::max(1, in.width / 2), std::max(1, in.height / 2));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c)
        out.at(x, y, c) =
            0.25 * (in.clamped(2 * x, 2 * y, c) + in.clamped(2 * x + 1, 2 * y, c) +
                    in.clamped(2 * x, 2 * y + 1, c) + in.clamped(2 * x + 1, 2 * y + 1, c));
  return out;
}

// resolution half, up: full pixel p reads the half image bilinearly at (p + 0.5) / 2 of its
// texel units (texel j's centre at j + 0.5), each texel clamped to the edge.
inline ImageD gaussianHalfUp(const ImageD& half, int width, int height) {
  ImageD out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double tx = (x + 0.5) / 2 - 0.5, ty = (y + 0.5) / 2 - 0.5;
      const int ix = int(std::floor(tx)), iy = int(std::floor(ty));
      const double fx = tx - ix, fy = ty - iy;
      for (int c = 0; c < 4; ++c)
        out.at(x, y, c) =
            (1 - fy) * ((1 - fx) * half.clamped(ix, iy, c) + fx * half.clamped(ix + 1, iy, c)) +
            fy * ((1 - fx) * half.clamped(ix, iy + 1, c) + fx * half.clamped(ix + 1, iy + 1, c));
    }
  return out;
}

// gaussian_blur at a quality setting: h then v, the h store rounded as in gaussianBlur. Half
// resolution: down, h and v at sigma / 2, up; the down, h and v stores rounded.
inline ImageD gaussianBlur(const ImageD& in, double sigma, const GaussianQuality& q,
                           bool fp16 = false) {
  if (q.half) {
    // The downsample anchors its 2x2 blocks at GL texel (0, 0), the bottom row, so the work
    // happens in GL row order (flipY): odd heights drop the image's top row, not its bottom.
    GaussianQuality full = q;
    full.half = false;
    const ImageD down = store(gaussianHalfDown(flipY(in)), fp16);
    const ImageD blurred = store(gaussianBlur(down, 0.5 * sigma, full, fp16), fp16);
    return flipY(gaussianHalfUp(blurred, in.width, in.height));
  }
  const std::vector<double> w = q.fourSigma ? gaussianWeights4(sigma) : gaussianWeights(sigma);
  auto pass = [&](const ImageD& img, int dx, int dy) {
    if (!q.linear) return gaussian1d(img, w, dx, dy);
    return gaussianLinear1d(img, w, dx, dy, q.filter ? q.filter : exactTapFilter);
  };
  return pass(store(pass(in, 1, 0), fp16), 0, 1);
}

// ---- box_blur ---------------------------------------------------------------------------------

// Mean of the (2r+1)^2 square around each pixel, clamp-to-edge.
inline ImageD boxMean(const ImageD& in, int r) {
  ImageD out(in.width, in.height);
  const double n = double((2 * r + 1) * (2 * r + 1));
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) s += in.clamped(x + dx, y + dy, c);
        out.at(x, y, c) = s / n;
      }
  return out;
}

// box_blur: the box applied `iterations` times; every iteration but the last stores rgba16f.
inline ImageD boxBlur(const ImageD& in, int radius, int iterations, bool fp16 = false) {
  ImageD cur = in;
  for (int k = 0; k < iterations; ++k) cur = boxMean(k == 0 ? cur : store(cur, fp16), radius);
  return cur;
}

}  // namespace fx::ref
