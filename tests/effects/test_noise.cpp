// effects/common/noise.glsl through tests/effects/noise_probe against tests/reference/noise.h:
// the hashes bit for bit, white noise's distribution, frames that differ and renders that
// repeat, and interleaved gradient noise, in compute and fragment modes.
#include "tests/effects/color_test_util.h"
#include "tests/reference/noise.h"

namespace {

using fx::effect::PassMode;

fx::effect::ExpandedChain noiseProbe(const std::string& what, int lane = 0, int stream = 0) {
  return fx::test::probeChain("noise_probe", R"({"what": ")" + what + R"(", "lane": )" +
                                                 std::to_string(lane) + R"(, "stream": )" +
                                                 std::to_string(stream) + "}");
}

// The 32-bit value a probe wrote as two 16-bit halves in channels c and c + 1.
uint32_t lane32(const fx::Image& img, int x, int y, int c) {
  const float* p = img.pixel(x, y);
  return uint32_t(p[c]) | (uint32_t(p[c + 1]) << 16u);
}

// The probe's GL pixel (x, py) where py counts rows from the bottom, as the shader's `pixel`.
int glRow(const fx::Image& img, int y) { return img.height - 1 - y; }

struct Moments {
  double mean = 0, variance = 0;
};

Moments moments(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= double(v.size());
  for (double x : v) m.variance += (x - m.mean) * (x - m.mean);
  m.variance /= double(v.size() - 1);
  return m;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const Moments ma = moments(a), mb = moments(b);
  double s = 0;
  for (size_t k = 0; k < a.size(); ++k) s += (a[k] - ma.mean) * (b[k] - mb.mean);
  return s / double(a.size() - 1) / std::sqrt(ma.variance * mb.variance);
}

std::vector<double> channel(const fx::Image& img, int c) {
  std::vector<double> v;
  v.reserve(size_t(img.width) * size_t(img.height));
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) v.push_back(img.pixel(x, y)[c]);
  return v;
}

}  // namespace

TEST_CASE("noise: pcg, pcg3d and pcg4d match the reference bit for bit, on every frame") {
  const std::vector<fx::Image> frames(3, fx::test::blankImage(61, 37));
  for (const char* what : {"pcg", "pcg3d", "pcg4d"})
    for (int lane : {0, 2}) {
      CAPTURE(what);
      CAPTURE(lane);
      const int stream = 12345;
      fx::test::sequenceEachMode(
          noiseProbe(what, lane, stream), frames, [&](PassMode, const std::vector<fx::Image>& out) {
            int wrong = 0;
            for (int f = 0; f < int(out.size()); ++f)
              for (int y = 0; y < out[0].height; ++y)
                for (int x = 0; x < out[0].width; ++x) {
                  const int py = glRow(out[0], y);
                  const fx::Image& img = out[size_t(f)];
                  uint32_t want[2];
                  if (std::string(what) == "pcg") {
                    want[0] = fx::ref::pcg(uint32_t(x) + 65536u * uint32_t(py));
                    want[1] = fx::ref::frameSeed(f);
                  } else if (std::string(what) == "pcg3d") {
                    const auto h = fx::ref::pcg3d({uint32_t(x), uint32_t(py), uint32_t(stream)});
                    want[0] = h[size_t(lane % 3)];
                    want[1] = h[size_t((lane + 1) % 3)];
                  } else {
                    const auto h =
                        fx::ref::pcg4d({uint32_t(x), uint32_t(py), uint32_t(f), uint32_t(stream)});
                    want[0] = h[size_t(lane)];
                    want[1] = h[size_t((lane + 1) % 4)];
                  }
                  if (lane32(img, x, y, 0) != want[0] || lane32(img, x, y, 2) != want[1]) ++wrong;
                }
            CHECK(wrong == 0);
          });
    }
  // Known values pin the reference itself (computed separately with Python's integers mod 2^32).
  CHECK(fx::ref::pcg(0u) == 129708002u);
  CHECK(fx::ref::pcg(1u) == 2831084092u);
}

TEST_CASE("noise: white noise is uniform below 1, exact, and uncorrelated across channels") {
  const int w = 256, h = 256;
  const std::vector<fx::Image> frames(1, fx::test::blankImage(w, h));
  fx::test::sequenceEachMode(
      noiseProbe("white", 0, 7), frames, [&](PassMode, const std::vector<fx::Image>& out) {
        const fx::Image& img = out[0];
        int wrong = 0, outside = 0;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const auto want = fx::ref::whiteNoise(x, glRow(img, y), 0, 7);
            for (int c = 0; c < 4; ++c) {
              const double v = img.pixel(x, y)[c];
              if (v != want[size_t(c)]) ++wrong;
              if (!(v >= 0.0 && v < 1.0)) ++outside;
            }
          }
        CHECK(wrong == 0);
        CHECK(outside == 0);
        const double n = double(w) * h;
        for (int c = 0; c < 4; ++c) {
          CAPTURE(c);
          const std::vector<double> v = channel(img, c);
          const Moments m = moments(v);
          // Uniform on [0, 1): mean 1/2, variance 1/12. The sample mean's standard deviation is
          // sqrt(1/12 / n) = 0.00113 and the sample variance's sqrt(1/180 / n) = 0.00029
          // (fourth central moment 1/80); 5 standard deviations either side.
          CHECK(std::abs(m.mean - 0.5) < 5.0 * std::sqrt(1.0 / 12.0 / n));
          CHECK(std::abs(m.variance - 1.0 / 12.0) < 5.0 * std::sqrt(1.0 / 180.0 / n));
          // 32 equal bins: chi-square with 31 degrees of freedom stays below 61.1 with
          // probability 0.999.
          std::vector<double> bins(32, 0.0);
          for (double x : v) bins[size_t(x * 32.0)] += 1.0;
          double chi2 = 0;
          for (double b : bins) chi2 += (b - n / 32.0) * (b - n / 32.0) / (n / 32.0);
          CHECK(chi2 < 61.1);
          // Independent channels and neighbours: |r| below 5 standard deviations (1/sqrt(n)).
          const std::vector<double> next = channel(img, (c + 1) % 4);
          CHECK(std::abs(correlation(v, next)) < 5.0 / std::sqrt(n));
          std::vector<double> right(v.begin() + 1, v.end()), left(v.begin(), v.end() - 1);
          CHECK(std::abs(correlation(left, right)) < 5.0 / std::sqrt(n));
        }
      });
}

TEST_CASE("noise: frame N and N+1 differ, a frame renders the same twice, streams differ") {
  const int w = 128, h = 96;
  const std::vector<fx::Image> frames(3, fx::test::blankImage(w, h));
  fx::test::forEachMode([&](PassMode mode) {
    auto a = fx::test::renderSequence(noiseProbe("white", 0, 3), frames, mode);
    auto b = fx::test::renderSequence(noiseProbe("white", 0, 3), frames, mode);
    auto other = fx::test::renderSequence(noiseProbe("white", 0, 4), frames, mode);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(other.ok());
    const double bound = 5.0 / std::sqrt(double(w) * h);
    for (size_t f = 0; f < 3; ++f) {
      CAPTURE(f);
      CHECK(a.value()[f].rgba == b.value()[f].rgba);  // deterministic for a given frame
      for (int c = 0; c < 4; ++c) {
        const std::vector<double> now = channel(a.value()[f], c);
        CHECK(std::abs(correlation(now, channel(other.value()[f], c))) < bound);
        if (f == 0) continue;
        const std::vector<double> before = channel(a.value()[f - 1], c);
        size_t same = 0;
        for (size_t k = 0; k < now.size(); ++k) same += now[k] == before[k] ? 1 : 0;
        // Two independent 24-bit values collide with probability 2^-24.
        CHECK(same <= 2);
        CHECK(std::abs(correlation(now, before)) < bound);
      }
    }
  });
}

TEST_CASE("noise: interleaved gradient noise matches the fp32 reference and changes per frame") {
  const std::vector<fx::Image> frames(4, fx::test::blankImage(67, 45));
  fx::test::sequenceEachMode(
      noiseProbe("ign"), frames, [&](PassMode, const std::vector<fx::Image>& out) {
        double worst = 0, mean = 0;
        for (int f = 0; f < 4; ++f)
          for (int y = 0; y < 45; ++y)
            for (int x = 0; x < 67; ++x) {
              const float* p = out[size_t(f)].pixel(x, y);
              const int py = glRow(out[0], y);
              worst = std::max(worst,
                               fx::ref::circularDistance(p[0], fx::ref::ign(float(x), float(py))));
              worst = std::max(worst, fx::ref::circularDistance(p[1], fx::ref::ignFrame(x, py, f)));
              CHECK((p[0] >= 0.0f && p[0] < 1.0f && p[1] >= 0.0f && p[1] < 1.0f));
              if (f == 0) mean += p[0];
            }
        // The inner dot product reaches (66 + 17) * 0.073 = 6 (ulp 4.8e-7); a GPU that fuses its
        // multiply-add rounds it differently by up to 2 ulps, which the factor 52.98 turns into
        // 5e-5 after the inner fract, plus the outer product's rounding (ulp 3.8e-6): 2e-4 bounds
        // it.
        CHECK(worst < 2e-4);
        MESSAGE("ign: worst circular distance " << worst);
        CHECK(std::abs(mean / (67.0 * 45.0) - 0.5) < 0.01);  // low discrepancy: close to 1/2
        // Consecutive frames shift the pattern, so the per-frame values differ almost everywhere.
        for (int f = 1; f < 4; ++f) {
          int same = 0;
          for (int y = 0; y < 45; ++y)
            for (int x = 0; x < 67; ++x)
              same +=
                  std::abs(out[size_t(f)].pixel(x, y)[1] - out[size_t(f - 1)].pixel(x, y)[1]) < 1e-3
                      ? 1
                      : 0;
          CHECK(same < 67 * 45 / 100);
        }
      });
}
