// The blue-noise texture (effects/common/blue_noise.png, tools/make-blue-noise.py) and its
// helpers in effects/common/noise.glsl, through tests/effects/blue_noise_probe: the file has flat
// histograms and little low-frequency energy (a statistic white noise fails), it tiles, the GLSL
// lookup reads exactly the file, and the per-frame shift is the R2 sequence. Also
// fx_gradient_noise against tests/reference/gradient_noise.h. Compute and fragment modes.
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "tests/effects/color_test_util.h"
#include "tests/reference/gradient_noise.h"

namespace {

using fx::effect::PassMode;

constexpr int kTile = 64;

// The file's bytes, channel c, as grid[y][x] with y the file's row (top first).
std::vector<std::vector<double>> fileChannel(int c) {
  auto img =
      fx::loadImage(fx::test::repoPath("effects/common/blue_noise.png"), fx::ColorSpace::raw);
  REQUIRE_MESSAGE(img.ok(), fx::errorText(img));
  REQUIRE(img->width == kTile);
  REQUIRE(img->height == kTile);
  std::vector<std::vector<double>> g(kTile, std::vector<double>(kTile));
  for (int y = 0; y < kTile; ++y)
    for (int x = 0; x < kTile; ++x)
      g[size_t(y)][size_t(x)] = std::round(img->pixel(x, y)[c] * 255.0);
  return g;
}

// The mean periodogram power at radial frequencies 0 < |k| <= 8 (of 32, the Nyquist limit)
// over the mean power at all non-zero frequencies: the share of low frequencies relative to a
// flat spectrum. White noise has a flat expected spectrum, so about 1; blue noise far less.
double lowFrequencyShare(const std::vector<std::vector<double>>& g) {
  const int n = kTile;
  double mean = 0;
  for (const auto& row : g)
    for (double v : row) mean += v;
  mean /= n * n;
  const double pi = std::acos(-1.0);
  std::vector<std::complex<double>> w(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) w[size_t(k)] = std::polar(1.0, -2.0 * pi * k / n);
  // The separable DFT: rows, then columns.
  std::vector<std::vector<std::complex<double>>> r(
      static_cast<size_t>(n), std::vector<std::complex<double>>(static_cast<size_t>(n)));
  for (int y = 0; y < n; ++y)
    for (int u = 0; u < n; ++u)
      for (int x = 0; x < n; ++x)
        r[size_t(y)][size_t(u)] += (g[size_t(y)][size_t(x)] - mean) * w[size_t(x * u % n)];
  double low = 0, all = 0;
  int lowCount = 0, allCount = 0;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      std::complex<double> f = 0;
      for (int y = 0; y < n; ++y) f += r[size_t(y)][size_t(u)] * w[size_t(y * v % n)];
      const double p = std::norm(f);
      const int fu = std::min(u, n - u), fv = std::min(v, n - v);
      const double radius = std::sqrt(double(fu * fu + fv * fv));
      if (radius == 0) continue;
      all += p;
      ++allCount;
      if (radius <= 8.0) {
        low += p;
        ++lowCount;
      }
    }
  return (low / lowCount) / (all / allCount);
}

fx::effect::ExpandedChain blueNoiseProbe(const std::string& what) {
  return fx::test::probeChain("blue_noise_probe", R"({"what": ")" + what + "\"}");
}

// The R2 shift of frame f, in double: floor(64 frac(f / g)), floor(64 frac(f / g^2)) with the
// plastic number g; equal to the shader's fixed-point value except within 2^-26 of a step,
// which the test's frames are not.
std::array<int, 2> r2Shift(int f) {
  const double g = 1.32471795724474602596;
  const double a = f / g, b = f / (g * g);
  return {int(std::floor(64.0 * (a - std::floor(a)))), int(std::floor(64.0 * (b - std::floor(b))))};
}

}  // namespace

TEST_CASE("blue noise: every byte value 16 times per channel, channels independent") {
  std::vector<std::vector<std::vector<double>>> ch;
  for (int c = 0; c < 4; ++c) ch.push_back(fileChannel(c));
  for (int c = 0; c < 4; ++c) {
    CAPTURE(c);
    std::vector<int> count(256, 0);
    for (const auto& row : ch[size_t(c)])
      for (double v : row) ++count[size_t(v)];
    int wrong = 0;
    for (int k : count) wrong += k == 16 ? 0 : 1;
    CHECK(wrong == 0);
    // Different seeds: the channels are not copies of each other (the correlation of 4096
    // independent uniforms is within 5 / sqrt(4096) = 0.078 of 0).
    const auto& a = ch[size_t(c)];
    const auto& b = ch[size_t((c + 1) % 4)];
    double sab = 0, saa = 0, sbb = 0;
    for (int y = 0; y < kTile; ++y)
      for (int x = 0; x < kTile; ++x) {
        const double p = a[size_t(y)][size_t(x)] - 127.5, q = b[size_t(y)][size_t(x)] - 127.5;
        sab += p * q;
        saa += p * p;
        sbb += q * q;
      }
    CHECK(std::abs(sab / std::sqrt(saa * sbb)) < 0.078);
  }
}

TEST_CASE("blue noise: little low-frequency energy, which white noise fails; it tiles") {
  for (int c = 0; c < 4; ++c) {
    CAPTURE(c);
    const auto g = fileChannel(c);
    // Void and cluster leaves almost nothing below a quarter of the Nyquist frequency (the file
    // has about 4e-4); 0.05 is far below white noise's 1.
    CHECK(lowFrequencyShare(g) < 0.05);
    // Tiling: neighbours across the seam differ as much as neighbours inside (the mean absolute
    // difference within 15 %; a tile cut from a larger pattern breaks this).
    double inside = 0, seam = 0;
    for (int y = 0; y < kTile; ++y) {
      for (int x = 0; x + 1 < kTile; ++x)
        inside += std::abs(g[size_t(y)][size_t(x)] - g[size_t(y)][size_t(x + 1)]);
      seam += std::abs(g[size_t(y)][kTile - 1] - g[size_t(y)][0]);
      seam += std::abs(g[kTile - 1][size_t(y)] - g[0][size_t(y)]);
    }
    inside /= kTile * (kTile - 1);
    seam /= 2 * kTile;
    CHECK(std::abs(seam - inside) < 0.15 * inside);
  }
  // White noise: 4096 uniform bytes. The share's periodogram bins are exponential with mean 1
  // and it averages about 200 of them in symmetric pairs, so it is 1 with a standard deviation
  // of about 0.1: above 0.5 at 5 standard deviations.
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::vector<double>> white(kTile, std::vector<double>(kTile));
  for (auto& row : white)
    for (double& v : row) v = byte(rng);
  const double share = lowFrequencyShare(white);
  CHECK(share > 0.5);
  CHECK_FALSE(share < 0.05);
}

TEST_CASE("blue noise: fx_blue_noise reads the file, repeating; fx_blue_noise_frame shifts by R2") {
  const int w = 70, h = 67;  // beyond one tile in both directions
  std::vector<std::vector<std::vector<double>>> ch;
  for (int c = 0; c < 4; ++c) ch.push_back(fileChannel(c));
  // GL row py of the texture is the file's row 63 - py; output row y is GL row h - 1 - y.
  auto expected = [&](int gx, int gy, int c) {
    const int tx = gx & 63, ty = gy & 63;
    return (ch[size_t(c)][size_t(63 - ty)][size_t(tx)] + 0.5) / 256.0;
  };
  const std::vector<fx::Image> frames(4, fx::test::blankImage(w, h));
  for (const char* what : {"blue", "blue_frame"}) {
    CAPTURE(what);
    fx::test::sequenceEachMode(
        blueNoiseProbe(what), frames, [&](PassMode, const std::vector<fx::Image>& out) {
          for (int f = 0; f < int(out.size()); ++f) {
            CAPTURE(f);
            const std::array<int, 2> s =
                std::string(what) == "blue" ? std::array<int, 2>{0, 0} : r2Shift(f);
            int wrong = 0;
            for (int y = 0; y < h; ++y)
              for (int x = 0; x < w; ++x)
                for (int c = 0; c < 4; ++c)
                  wrong += out[size_t(f)].pixel(x, y)[c] ==
                                   float(expected(x + s[0], h - 1 - y + s[1], c))
                               ? 0
                               : 1;
            CHECK(wrong == 0);
          }
        });
  }
  // The first shifts, as the R2 sequence gives them (0; 48, 36; 32, 8; 16, 45).
  CHECK(r2Shift(0) == std::array<int, 2>{0, 0});
  CHECK(r2Shift(1) == std::array<int, 2>{48, 36});
}

TEST_CASE("gradient noise: matches the reference, 0 on the lattice, within [-1.1, 1.1]") {
  const int w = 61, h = 45;
  const std::vector<fx::Image> frames(3, fx::test::blankImage(w, h));
  fx::test::sequenceEachMode(
      blueNoiseProbe("gradient"), frames, [&](PassMode, const std::vector<fx::Image>& out) {
        for (int f = 0; f < int(out.size()); ++f) {
          int wrong = 0, outside = 0, lattice = 0;
          for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
              const double qx = x / 8.0, qy = (h - 1 - y) / 8.0;
              const double want[2] = {fx::ref::gradientNoise(qx, qy, 0.25 * f),
                                      fx::ref::gradientNoise(qx - 40.5, qy - 40.5, 3.75)};
              for (int c = 0; c < 2; ++c) {
                const double g = out[size_t(f)].pixel(x, y)[c];
                // About 30 fp32 operations on values of magnitude <= 3 (offsets, fades, dot
                // products, trilinear mixes): 256 ulps of 1 bounds their rounding.
                wrong += std::abs(g - want[c]) <= 256.0 * std::ldexp(1.0, -24) ? 0 : 1;
                outside += std::abs(g) <= 1.1 ? 0 : 1;
              }
              if (x % 8 == 0 && (h - 1 - y) % 8 == 0 && f % 4 == 0)
                lattice += out[size_t(f)].pixel(x, y)[0] == 0.0f ? 0 : 1;
            }
          CHECK(wrong == 0);
          CHECK(outside == 0);
          CHECK(lattice == 0);
        }
      });
}
