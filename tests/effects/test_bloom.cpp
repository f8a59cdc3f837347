// bloom against tests/reference/bloom.h: threshold, 13-tap pyramid with the Karis average,
// tent upsample, combine; NaN, Inf and huge pixels must not spread.
#include "tests/reference/bloom.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "tests/effects/effect_harness.h"
#include "tests/expanded_lookup.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::BloomParams;
using fx::ref::ImageD;
using fx::test::Diff;
using fx::test::RenderResult;

std::string chainFor(const BloomParams& p, const std::string& format = "rgba32f") {
  return fx::test::oneEffectChain("bloom",
                                  "\"threshold\": " + std::to_string(p.threshold) +
                                      ", \"knee\": " + std::to_string(p.knee) +
                                      ", \"intensity\": " + std::to_string(p.intensity) +
                                      ", \"levels\": " + std::to_string(p.levels),
                                  format);
}

std::string sizeName(const fx::Image& img) {
  return std::to_string(img.width) + "x" + std::to_string(img.height);
}

// HDR-ish noise: most pixels below the threshold, some far above it.
fx::Image hdrNoise(int w, int h, uint32_t seed) {
  fx::Image img = fx::test::noiseImage(w, h, seed, 0.0f, 1.0f);
  for (size_t k = 0; k < img.rgba.size(); ++k)
    if (k % 4 != 3) img.rgba[k] = 4.0f * img.rgba[k] * img.rgba[k] * img.rgba[k];  // [0, 4)
  return img;
}

// fp32 expansion in both modes against the reference, every pixel, `tol` absolute.
void checkFp32(const fx::Image& input, const BloomParams& p, double tol) {
  auto chain = fx::test::chainFromText(chainFor(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(chain.value(), input, [&](PassMode mode, const RenderResult& r) {
    CHECK(r.passes.size() == size_t(2 + 2 * p.levels));
    const ImageD ref = fx::ref::bloom(fx::ref::toDouble(r.input), p).output;
    const Diff d = fx::test::compareRef(r.output, ref);
    fx::test::reportDiff("bloom " + sizeName(input) + " levels " + std::to_string(p.levels) +
                             " knee " + std::to_string(p.knee) + " " + fx::test::modeName(mode),
                         d);
    CHECK(!d.nonFinite);
    CHECK_MESSAGE(d.maxAbs <= tol, sizeName(input) << " levels " << p.levels << ": " << d.maxAbs
                                                   << " at " << d.x << "," << d.y << " c" << d.c);
  });
}

// The fp16 bound of the native test (derivation there): 2 (1 + 2L) 2^-10 S intensity / L.
double fp16Bound(const BloomParams& p, double largestStored) {
  return p.intensity / p.levels * 2.0 * (1 + 2 * p.levels) * std::ldexp(1.0, -10) * largestStored;
}

// fp32 rounds each of a few dozen operations by 2^-24: 1e-6 of the largest stored value, plus
// the blur-class 1e-4.
double fp32Bound(const BloomParams& p, double largestStored) {
  return 1e-4 + 1e-6 * largestStored * p.intensity / p.levels;
}

}  // namespace

TEST_CASE("bloom: the pyramid expands as down[i-1] / up[i-1] with fallbacks") {
  BloomParams p;
  p.levels = 4;
  auto chain = fx::test::chainFromText(chainFor(p));
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  auto src = [&](const std::string& pass, const std::string& sampler) {
    const fx::effect::PassProgram* prog = fx::test::findProgram(chain.value(), pass);
    REQUIRE_MESSAGE(prog != nullptr, pass);
    for (const auto& b : prog->samplers)
      if (b.sampler == sampler) return b.resource;
    return std::string("?");
  };
  CHECK(src("bloom/down[0]", "src") == "bloom/bright");
  CHECK(src("bloom/down[3]", "src") == "bloom/down[2]");
  CHECK(src("bloom/up[0]", "coarse") == "bloom/down[3]");
  CHECK(src("bloom/up[0]", "fine") == "bloom/down[2]");
  CHECK(src("bloom/up[2]", "fine") == "bloom/down[0]");
  CHECK(src("bloom/up[3]", "coarse") == "bloom/up[2]");
  CHECK(src("bloom/up[3]", "fine") == "bloom/bright");
  // A non-repeated pass's "up[N-1]" is up's last instance (N counts the referenced pass).
  CHECK(src("bloom/combine", "bloom") == "bloom/up[3]");
}

TEST_CASE("bloom: matches the reference in both modes (fp32, 1e-4 absolute)") {
  // All filtering is texelFetch taps with exact weights (13-tap boxes, 1/16 tent weights), so
  // only fp32 rounding separates GPU and reference: ~1e-6 at these magnitudes (up to ~4 plus
  // the bloom). 1e-4 absolute is the blur-class bound.
  const fx::Image input = hdrNoise(128, 96, 31);
  BloomParams p{1.0, 0.5, 0.8, 5};  // threshold, knee, intensity, levels
  checkFp32(input, p, 1e-4);
  p.knee = 0.0;  // hard threshold
  p.levels = 3;
  checkFp32(input, p, 1e-4);
}

TEST_CASE("bloom: 1x1 and odd sizes, more levels than the pyramid has") {
  // 67x33 halves to 33x16, 16x8, 8x4, 4x2, 2x1, 1x1, 1x1: levels 8 keeps going at 1x1. A 1x1
  // or 3x5 input is 1x1 from the first step on; every read clamps.
  BloomParams p{0.5, 0.5, 1.0, 8};  // threshold, knee, intensity, levels
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {67, 33}, {2, 1}}) {
    checkFp32(hdrNoise(w, h, uint32_t(w * 31 + h)), p, 1e-4);
  }
  p.levels = 1;
  checkFp32(hdrNoise(67, 33, 2), p, 1e-4);
}

TEST_CASE("bloom: a flat image above the threshold adds exactly intensity * its excess") {
  // Every level of a constant image is the constant; the sum of `levels` levels over levels is
  // it again: out = c + intensity * (c - threshold) per channel, here with c = 3, t = 1.
  fx::Image input = fx::test::noiseImage(40, 24, 1);
  for (size_t k = 0; k < input.rgba.size(); ++k) input.rgba[k] = k % 4 == 3 ? 1.0f : 3.0f;
  const BloomParams p{1.0, 0.0, 0.5, 4};  // threshold, knee, intensity, levels
  auto chain = fx::test::chainFromText(chainFor(p), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::renderEachMode(chain.value(), input, [](PassMode, const RenderResult& r) {
    const Diff d =
        fx::test::compare(r.output, [](int, int, int c) { return c == 3 ? 1.0 : 3.0 + 0.5 * 2.0; });
    CHECK_MESSAGE(d.maxAbs <= 1e-5, d.maxAbs);
  });
}

TEST_CASE("bloom: NaN, Inf, 1e6 and 70000 pixels do not spread") {
  // The threshold pass maps non-finite values to 0 and clamps to [0, 65504], so no intermediate
  // holds Inf or NaN (an rgba16f store of 70000 overflows: Inf, or 65504 where it truncates), and
  // one NaN cannot poison a whole pyramid level. The bad pixels themselves pass through the
  // combine unchanged (plus bloom): NaN stays NaN, Inf stays Inf, 1e6 becomes 1e6 + bloom.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  fx::Image input = hdrNoise(64, 48, 77);
  struct Bad {
    int x, y, c;
    float v;
  };
  const Bad bad[] = {{10, 10, 0, nan},    {40, 12, 1, inf}, {20, 30, 2, -inf}, {50, 40, 0, 1e6f},
                     {0, 0, 1, 70000.0f}, {63, 47, 0, nan}, {30, 20, 0, 7e4f}, {5, 40, 1, -5.0f}};
  for (const Bad& b : bad) input.pixel(b.x, b.y)[b.c] = b.v;
  input.pixel(30, 20)[1] = 70000.0f;
  input.pixel(30, 20)[2] = 70000.0f;      // a white 70000 pixel
  const BloomParams p{1.0, 0.5, 0.7, 6};  // threshold, knee, intensity, levels
  // fp32: everything rgba32f. fp16: rgba16f levels with an rgba32f input, so 1e6 and 70000
  // reach the effect as they are. fp16in: an rgba16f input too, whose upload may turn 1e6 and
  // 70000 into Inf (or clamp them) before the effect sees them.
  for (const char* variant : {"fp32", "fp16", "fp16in"}) {
    const bool fp32 = variant == std::string("fp32");
    const bool fp16in = variant == std::string("fp16in");
    auto chain = fx::test::chainFromText(
        chainFor(p), fp32 ? fx::test::fp32Options() : fx::effect::ExpandOptions{});
    REQUIRE(chain.ok());
    const fx::test::RenderOptions how{
        1, fp16in ? fx::graph::Format::rgba16f : fx::graph::Format::rgba32f};
    fx::test::renderEachMode(chain.value(), input, how, [&](PassMode mode, const RenderResult& r) {
      const std::string what = std::string(variant) + " " + fx::test::modeName(mode);
      CAPTURE(what);
      const fx::ref::BloomResult ref = fx::ref::bloom(fx::ref::toDouble(r.input), p, !fp32);
      CHECK(ref.largestStored <= 65504.0);
      auto isBad = [&](int x, int y) {
        for (const Bad& b : bad)
          if (b.x == x && b.y == y) return true;
        return false;
      };
      int badChannels = 0;
      for (int y = 0; y < input.height; ++y)
        for (int x = 0; x < input.width; ++x)
          for (int c = 0; c < 4; ++c) {
            const double g = r.output.pixel(x, y)[c], e = ref.output.at(x, y, c);
            if (!isBad(x, y)) {
              REQUIRE_MESSAGE(std::isfinite(g),
                              "pixel " << x << "," << y << " c" << c << " = " << g);
              continue;
            }
            if (std::isnan(e)) {
              ++badChannels;
              CHECK_MESSAGE(std::isnan(g), x << "," << y << " c" << c << ": " << g);
            } else if (std::isinf(e)) {
              ++badChannels;
              CHECK_MESSAGE(g == e, x << "," << y << " c" << c << ": " << g);
            } else {
              // 1e6 + bloom in fp32: within a few ulps of the magnitude.
              CHECK_MESSAGE(std::abs(g - e) <= 1e-6 * std::abs(e) + 1e-3,
                            x << "," << y << " c" << c << ": " << g << " vs " << e);
            }
          }
      // Exactly the non-finite input channels stay non-finite: NaN, Inf, -Inf, NaN, plus, for an
      // rgba16f input, whatever the upload made of the values above 65504 (Mesa: 65504).
      int inputBad = 0;
      for (float v : r.input.rgba) inputBad += !std::isfinite(v);
      CHECK(inputBad >= 4);
      CHECK(badChannels == inputBad);
      if (fp16in && std::getenv("FX_EFFECT_ERRORS"))
        MESSAGE("rgba16f upload of 1e6: " << r.input.pixel(50, 40)[0]
                                          << ", of 70000: " << r.input.pixel(0, 0)[1]);
      // Everything else matches the reference. Near the clamped pixels the bloom is in the
      // thousands, so both bounds scale with the largest stored value S.
      const double tol = fp32 ? fp32Bound(p, ref.largestStored) : fp16Bound(p, ref.largestStored);
      double worst = 0.0;
      for (int y = 0; y < input.height; ++y)
        for (int x = 0; x < input.width; ++x)
          for (int c = 0; c < 4; ++c)
            if (!isBad(x, y))
              worst = std::max(worst,
                               std::abs(double(r.output.pixel(x, y)[c]) - ref.output.at(x, y, c)));
      fx::test::reportDiff("bloom bad pixels " + what, {worst, 0, 0, 0, 0, false});
      CHECK_MESSAGE(worst <= tol, worst << " > " << tol);
    });
  }
}

TEST_CASE("bloom: native rgba16f pyramid within the fp16 round-toward-zero bound") {
  // rgba16f input, bright, 2 * levels pyramid textures; rgba32f output. The reference truncates
  // at each of those 1 + 2L stores, leaving at most 1 ulp (2^-10 |v|) per store where fp32 and
  // double fall on different sides of an fp16 step. Each down/up step is a weighted mean
  // (weights summing to 1; the Karis weights move with the values, which at most doubles an
  // input error) and up adds one level per step, so an error made at any store reaches the
  // bloom sum at most twice its size: |bloom error| <= 2 (1 + 2L) 2^-10 S, S = the largest value
  // stored, and the output carries intensity / L of it.
  const fx::Image input = hdrNoise(96, 72, 5);
  const BloomParams p{1.0, 0.5, 1.0, 5};  // threshold, knee, intensity, levels
  auto chain = fx::test::chainFromText(chainFor(p));
  REQUIRE(chain.ok());
  const fx::test::RenderOptions how{1, fx::graph::Format::rgba16f};
  fx::test::renderEachMode(chain.value(), input, how, [&](PassMode mode, const RenderResult& r) {
    const fx::ref::BloomResult ref = fx::ref::bloom(fx::ref::toDouble(r.input), p, true);
    const double tol = fp16Bound(p, ref.largestStored);
    const Diff d = fx::test::compareRef(r.output, ref.output);
    fx::test::reportDiff(std::string("bloom fp16 ") + fx::test::modeName(mode) + " (tol " +
                             std::to_string(tol) + ")",
                         d);
    CHECK(!d.nonFinite);
    CHECK_MESSAGE(d.maxAbs <= tol, d.maxAbs << " > " << tol);
  });
}

TEST_CASE("bloom: a 1x1 image of 1e6 saturates every level at 65504, never Inf") {
  // Sanitized to 65504, thresholded to 65503; each up step adds a level to an upsampled level,
  // 2 * 65503, which the up pass clamps to 65504 so rgba16f stores stay finite. The output is
  // 1e6 + intensity / levels * 65504.
  fx::Image input = fx::test::noiseImage(1, 1, 1);
  input.rgba = {1e6f, 1e6f, 1e6f, 1.0f};
  const BloomParams p{1.0, 0.5, 0.7, 8};  // threshold, knee, intensity, levels
  for (bool fp32 : {true, false}) {
    auto chain = fx::test::chainFromText(
        chainFor(p), fp32 ? fx::test::fp32Options() : fx::effect::ExpandOptions{});
    REQUIRE(chain.ok());
    fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
      const fx::ref::BloomResult ref = fx::ref::bloom(fx::ref::toDouble(r.input), p, !fp32);
      CHECK(ref.up.back().at(0, 0, 0) == 65504.0);
      const double expected = double(1e6f) + double(0.7f) / 8.0 * 65504.0;
      CHECK(ref.output.at(0, 0, 0) == doctest::Approx(expected).epsilon(1e-12));
      for (int c = 0; c < 3; ++c)
        CHECK_MESSAGE(double(r.output.pixel(0, 0)[c]) == doctest::Approx(expected).epsilon(1e-7),
                      (fp32 ? "fp32" : "fp16"));
      CHECK(r.output.pixel(0, 0)[3] == 1.0f);
    });
  }
}
