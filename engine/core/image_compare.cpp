#include "engine/core/image_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/srgb.h"

namespace fx {
namespace {

constexpr int kSsimRadius = 5;  // 11 taps: scipy's gaussian_filter with truncate 3.5 at sigma 1.5
constexpr double kSsimSigma = 1.5;

double display(double v, DisplayEncoding encoding) {
  const double c = std::clamp(v, 0.0, 1.0);
  return encoding == DisplayEncoding::srgb ? linearToSrgb(c) : c;
}

int code(double displayValue) { return int(std::lround(displayValue * 255.0)); }

// Mirrors an index into [0, n) the way "d c b a | a b c d" does (half-sample symmetric), so a
// window at the border sees the image's own pixels.
int mirror(int i, int n) {
  if (n == 1) return 0;
  const int period = 2 * n;
  i %= period;
  if (i < 0) i += period;
  return i < n ? i : period - 1 - i;
}

// Separable Gaussian filter of one channel, mirrored edges.
std::vector<double> gaussian(const std::vector<double>& src, int w, int h) {
  double weights[2 * kSsimRadius + 1];
  double sum = 0;
  for (int k = -kSsimRadius; k <= kSsimRadius; ++k)
    sum += weights[k + kSsimRadius] = std::exp(-0.5 * k * k / (kSsimSigma * kSsimSigma));
  for (double& wgt : weights) wgt /= sum;
  std::vector<double> rows(src.size()), out(src.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int k = -kSsimRadius; k <= kSsimRadius; ++k)
        acc += weights[k + kSsimRadius] * src[size_t(y) * w + mirror(x + k, w)];
      rows[size_t(y) * w + x] = acc;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int k = -kSsimRadius; k <= kSsimRadius; ++k)
        acc += weights[k + kSsimRadius] * rows[size_t(mirror(y + k, h)) * w + x];
      out[size_t(y) * w + x] = acc;
    }
  return out;
}

double luma(const float* p, DisplayEncoding encoding) {
  return 0.2126 * display(p[0], encoding) + 0.7152 * display(p[1], encoding) +
         0.0722 * display(p[2], encoding);
}

}  // namespace

double ssim(const std::vector<double>& a, const std::vector<double>& b, int width, int height) {
  std::vector<double> aa(a.size()), bb(a.size()), ab(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    aa[i] = a[i] * a[i];
    bb[i] = b[i] * b[i];
    ab[i] = a[i] * b[i];
  }
  const std::vector<double> ma = gaussian(a, width, height), mb = gaussian(b, width, height);
  const std::vector<double> saa = gaussian(aa, width, height), sbb = gaussian(bb, width, height),
                            sab = gaussian(ab, width, height);
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  // Windows that reach past the border see mirrored pixels; like the reference implementation,
  // the mean leaves them out where the image is large enough to have any other.
  const int mx = width > 2 * kSsimRadius ? kSsimRadius : 0;
  const int my = height > 2 * kSsimRadius ? kSsimRadius : 0;
  double sum = 0;
  size_t count = 0;
  for (int y = my; y < height - my; ++y)
    for (int x = mx; x < width - mx; ++x) {
      const size_t i = size_t(y) * width + x;
      const double va = saa[i] - ma[i] * ma[i], vb = sbb[i] - mb[i] * mb[i];
      const double cov = sab[i] - ma[i] * mb[i];
      sum += (2 * ma[i] * mb[i] + c1) * (2 * cov + c2) /
             ((ma[i] * ma[i] + mb[i] * mb[i] + c1) * (va + vb + c2));
      ++count;
    }
  return count ? sum / double(count) : 1.0;
}

std::optional<ImageError> compareImages(const Image& test, const Image& reference,
                                        DisplayEncoding encoding) {
  if (test.width != reference.width || test.height != reference.height ||
      test.rgba.size() != reference.rgba.size())
    return std::nullopt;
  ImageError e;
  const size_t pixels = size_t(test.width) * size_t(test.height);
  double squares = 0, peak = 1;
  size_t samples = 0, overOne = 0;
  std::vector<double> lumaTest(pixels), lumaRef(pixels);
  for (size_t i = 0; i < pixels; ++i) {
    const float* t = &test.rgba[i * 4];
    const float* r = &reference.rgba[i * 4];
    if (!std::isfinite(r[0]) || !std::isfinite(r[1]) || !std::isfinite(r[2])) {
      ++e.referenceNonFinite;
      continue;
    }
    if (!std::isfinite(t[0]) || !std::isfinite(t[1]) || !std::isfinite(t[2])) {
      ++e.nonFinite;
      continue;
    }
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = double(t[c]) - double(r[c]);
      e.maxAbs = std::max(e.maxAbs, std::abs(d));
      squares += d * d;
      peak = std::max(peak, std::abs(double(r[c])));
      worst =
          std::max(worst, std::abs(code(display(t[c], encoding)) - code(display(r[c], encoding))));
    }
    samples += 3;
    e.maxSteps = std::max(e.maxSteps, worst);
    overOne += worst > 1;
    lumaTest[i] = luma(t, encoding);
    lumaRef[i] = luma(r, encoding);
  }
  const double inf = std::numeric_limits<double>::infinity();
  e.rmse = samples ? std::sqrt(squares / double(samples)) : 0;
  e.psnr = e.rmse > 0 ? 20 * std::log10(peak / e.rmse) : inf;
  e.overOneStep = pixels ? double(overOne + e.nonFinite) / double(pixels) : 0;
  e.ssim = ssim(lumaTest, lumaRef, test.width, test.height);
  if (e.nonFinite) {
    e.maxAbs = e.rmse = inf;
    e.psnr = -inf;
    e.maxSteps = 255;
  }
  return e;
}

}  // namespace fx
