// bloom against tests/reference/bloom.h: threshold, 13-tap pyramid with the Karis average,
// tent upsample, combine, in every quality (exact texel math, fast bilinear taps, dual Kawase's
// bilinear 5 down and 8 up, the box's 2x2 mean); NaN, Inf and huge pixels must not spread.
#include "tests/reference/bloom.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "tests/effects/color_test_util.h"
#include "tests/effects/effect_harness.h"
#include "tests/expanded_lookup.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::BloomParams;
using fx::ref::ImageD;
using fx::test::Diff;
using fx::test::RenderResult;

const char* const kQualities[] = {"exact", "fast", "dual_kawase", "box"};

// The qualities whose taps are hardware bilinear reads, with fastBound's filter error.
bool isFast(const std::string& quality) { return quality == "fast" || quality == "dual_kawase"; }

// The reference's filters for a quality: exact and fast share Jimenez's (fast differs only in how
// it reads them).
BloomParams withPath(BloomParams p, const std::string& quality) {
  p.path = quality == "dual_kawase" ? fx::ref::BloomPath::dualKawase
           : quality == "box"       ? fx::ref::BloomPath::box
                                    : fx::ref::BloomPath::jimenez;
  return p;
}

std::string bloomChainJson(const BloomParams& p, const std::string& quality,
                           const std::string& format = "rgba32f") {
  return fx::test::oneEffectChain(
      "bloom",
      "\"threshold\": " + std::to_string(p.threshold) + ", \"knee\": " + std::to_string(p.knee) +
          ", \"intensity\": " + std::to_string(p.intensity) +
          ", \"levels\": " + std::to_string(p.levels) + ", \"quality\": \"" + quality + "\"",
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

// The fp16 bound of the native test (derivation there): 2 (1 + 2L) 2^-10 S intensity / L.
double fp16Bound(const BloomParams& p, double largestStored) {
  return p.intensity / p.levels * 2.0 * (1 + 2 * p.levels) * std::ldexp(1.0, -10) * largestStored;
}

// fp32 rounds each of a few dozen operations by 2^-24: 1e-6 of the largest stored value, plus
// the blur-class 1e-4.
double fp32Bound(const BloomParams& p, double largestStored) {
  return 1e-4 + 1e-6 * largestStored * p.intensity / p.levels;
}

// What the fast path adds to the exact path's error when the filter gets each tap's fraction
// wrong by at most e per axis. A bilinear tap then moves by at most e times the spread of its
// texels per axis, 2 e S in all (S the largest value stored), and so does each down or up step,
// a weighted mean of taps. As in the fp16 bound, an error made at any of the 2L steps reaches
// the bloom sum at most twice its size, and the output carries intensity / L of the sum:
// 2 * 2L * 2 e S * intensity / L = 8 e S intensity.
double fastBound(const BloomParams& p, double largestStored, double e) {
  return 8.0 * e * largestStored * p.intensity;
}

// e for this GPU's filter. llvmpipe filters with fp32 weights: a tap's texel coordinate x (at
// most the side + 2) becomes uv = x * (1 / side) and back x' = uv * side - 0.5 in fp32, about 4
// roundings of 2^-24 x. Hardware keeps 8 fractional bits of the weight (NVIDIA; the Direct3D
// minimum): the fractions 1/2 of the downsample are on that grid, the tent's 5/6, 3/10, 7/10
// and 1/6 are not, and a tap placed a hair low truncates a whole step, so e = 2^-8.
double bloomFilterStep(int side) {
  return fx::test::isLlvmpipe() ? 4.0 * std::ldexp(1.0, -24) * (side + 3) : std::ldexp(1.0, -8);
}

// fp32 expansion in both modes against the reference, every pixel, within `tol` absolute for
// exact and `tol` plus fastBound for fast.
void checkBloomFp32(const fx::Image& input, const BloomParams& p, const std::string& quality,
                    double tol) {
  auto chain = fx::test::chainFromText(bloomChainJson(p, quality), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(chain.value(), input, [&](PassMode mode, const RenderResult& r) {
    CHECK(r.passes.size() == size_t(2 + 2 * p.levels));
    const fx::ref::BloomResult ref =
        fx::ref::bloom(fx::ref::toDouble(r.input), withPath(p, quality));
    const double bound =
        tol + (isFast(quality) ? fastBound(p, ref.largestStored,
                                           bloomFilterStep(std::max(input.width, input.height)))
                               : 0.0);
    const Diff d = fx::test::compareRef(r.output, ref.output);
    fx::test::reportDiff("bloom " + quality + " " + sizeName(input) + " levels " +
                             std::to_string(p.levels) + " knee " + std::to_string(p.knee) + " " +
                             fx::test::modeName(mode) + " (tol " + std::to_string(bound) + ")",
                         d);
    CHECK(!d.nonFinite);
    CHECK_MESSAGE(d.maxAbs <= bound, quality << " " << sizeName(input) << " levels " << p.levels
                                             << ": " << d.maxAbs << " at " << d.x << "," << d.y
                                             << " c" << d.c);
  });
}

}  // namespace

TEST_CASE("bloom: the pyramid expands as down[i-1] / up[i-1] with fallbacks") {
  BloomParams p;
  p.levels = 4;
  auto chain = fx::test::chainFromText(bloomChainJson(p, "exact"));
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  auto src = [&](const std::string& pass, const std::string& sampler) {
    const fx::effect::PassProgram* prog = fx::test::findProgram(chain.value(), pass);
    REQUIRE_MESSAGE(prog != nullptr, pass);
    for (const auto& b : prog->samplers)
      if (b.sampler == sampler) return b.resource;
    return std::string("?");
  };
  // The outputs are the levels of two textures (effects/bloom/effect.json, "level"): bright is
  // level 0 of down_levels and down[k] level k + 1; up[i] is level N-1-i of up_levels.
  CHECK(src("bloom/down[0]", "src") == "bloom/down_levels.mip[0]");   // bright
  CHECK(src("bloom/down[3]", "src") == "bloom/down_levels.mip[3]");   // down[2]
  CHECK(src("bloom/up[0]", "coarse") == "bloom/down_levels.mip[4]");  // down[3]
  CHECK(src("bloom/up[0]", "fine") == "bloom/down_levels.mip[3]");    // down[2]
  CHECK(src("bloom/up[2]", "fine") == "bloom/down_levels.mip[1]");    // down[0]
  CHECK(src("bloom/up[3]", "coarse") == "bloom/up_levels.mip[1]");    // up[2]
  CHECK(src("bloom/up[3]", "fine") == "bloom/down_levels.mip[0]");    // bright
  // A non-repeated pass's "up[N-1]" is up's last instance (N counts the referenced pass).
  CHECK(src("bloom/combine", "bloom") == "bloom/up_levels.mip[0]");  // up[3]
}

TEST_CASE("bloom: matches the reference in both modes and both qualities (fp32)") {
  // exact: all filtering is texelFetch taps with exact weights (13-tap boxes, 1/16 tent
  // weights), so only fp32 rounding separates GPU and reference: ~1e-6 at these magnitudes (up
  // to ~4 plus the bloom). 1e-4 absolute is the blur-class bound. fast: the same plus fastBound
  // for the filter's weights.
  const fx::Image input = hdrNoise(128, 96, 31);
  for (const char* quality : kQualities) {
    BloomParams p{1.0, 0.5, 0.8, 5};  // threshold, knee, intensity, levels
    checkBloomFp32(input, p, quality, 1e-4);
    p.knee = 0.0;  // hard threshold
    p.levels = 3;
    checkBloomFp32(input, p, quality, 1e-4);
  }
}

TEST_CASE("bloom: 1x1 and odd sizes, more levels than the pyramid has") {
  // 67x33 halves to 33x16, 16x8, 8x4, 4x2, 2x1, 1x1, 1x1: levels 8 keeps going at 1x1. A 1x1
  // or 3x5 input is 1x1 from the first step on; every read clamps.
  // The fast path's taps sit at the input's own texel coordinates and clamp to edge, so they
  // hit the same texels as the exact path's fetches at every size.
  for (const char* quality : kQualities) {
    BloomParams p{0.5, 0.5, 1.0, 8};  // threshold, knee, intensity, levels
    for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {67, 33}, {2, 1}, {1, 7}, {129, 65}})
      checkBloomFp32(hdrNoise(w, h, uint32_t(w * 31 + h)), p, quality, 1e-4);
    p.levels = 1;
    checkBloomFp32(hdrNoise(67, 33, 2), p, quality, 1e-4);
  }
}

TEST_CASE("bloom: a flat image above the threshold adds exactly intensity * its excess") {
  // Every level of a constant image is the constant; the sum of `levels` levels over levels is
  // it again: out = c + intensity * (c - threshold) per channel, here with c = 3, t = 1.
  fx::Image input = fx::test::noiseImage(40, 24, 1);
  for (size_t k = 0; k < input.rgba.size(); ++k) input.rgba[k] = k % 4 == 3 ? 1.0f : 3.0f;
  // Bilinear weights sum to 1 up to fp32 rounding, so the fast path keeps the constant too.
  const BloomParams p{1.0, 0.0, 0.5, 4};  // threshold, knee, intensity, levels
  for (const char* quality : kQualities) {
    auto chain = fx::test::chainFromText(bloomChainJson(p, quality), fx::test::fp32Options());
    REQUIRE(chain.ok());
    fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
      const Diff d = fx::test::compare(
          r.output, [](int, int, int c) { return c == 3 ? 1.0 : 3.0 + 0.5 * 2.0; });
      CHECK_MESSAGE(d.maxAbs <= 1e-5, quality << ": " << d.maxAbs);
    });
  }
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
  for (const char* quality : kQualities)
    for (const char* variant : {"fp32", "fp16", "fp16in"}) {
      const bool fp32 = variant == std::string("fp32");
      const bool fp16in = variant == std::string("fp16in");
      auto chain = fx::test::chainFromText(
          bloomChainJson(p, quality), fp32 ? fx::test::fp32Options() : fx::effect::ExpandOptions{});
      REQUIRE(chain.ok());
      const fx::test::RenderOptions how{
          1, fp16in ? fx::graph::Format::rgba16f : fx::graph::Format::rgba32f};
      fx::test::renderEachMode(
          chain.value(), input, how, [&](PassMode mode, const RenderResult& r) {
            const std::string what =
                std::string(quality) + " " + variant + " " + fx::test::modeName(mode);
            CAPTURE(what);
            const fx::ref::BloomResult ref =
                fx::ref::bloom(fx::ref::toDouble(r.input), withPath(p, quality), !fp32);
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
            // Exactly the non-finite input channels stay non-finite: NaN, Inf, -Inf, NaN, plus, for
            // an rgba16f input, whatever the upload made of the values above 65504 (Mesa: 65504).
            int inputBad = 0;
            for (float v : r.input.rgba) inputBad += !std::isfinite(v);
            CHECK(inputBad >= 4);
            CHECK(badChannels == inputBad);
            if (fp16in && std::getenv("FX_EFFECT_ERRORS"))
              MESSAGE("rgba16f upload of 1e6: " << r.input.pixel(50, 40)[0]
                                                << ", of 70000: " << r.input.pixel(0, 0)[1]);
            // Everything else matches the reference. Near the clamped pixels the bloom is in the
            // thousands, so both bounds scale with the largest stored value S.
            const double tol =
                (fp32 ? fp32Bound(p, ref.largestStored) : fp16Bound(p, ref.largestStored)) +
                (isFast(quality) ? fastBound(p, ref.largestStored, bloomFilterStep(64)) : 0.0);
            double worst = 0.0;
            for (int y = 0; y < input.height; ++y)
              for (int x = 0; x < input.width; ++x)
                for (int c = 0; c < 4; ++c)
                  if (!isBad(x, y))
                    worst = std::max(
                        worst, std::abs(double(r.output.pixel(x, y)[c]) - ref.output.at(x, y, c)));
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
  // The fast path adds fastBound for its filter weights.
  const fx::Image input = hdrNoise(96, 72, 5);
  const BloomParams p{1.0, 0.5, 1.0, 5};  // threshold, knee, intensity, levels
  for (const char* quality : kQualities) {
    auto chain = fx::test::chainFromText(bloomChainJson(p, quality));
    REQUIRE(chain.ok());
    const fx::test::RenderOptions how{1, fx::graph::Format::rgba16f};
    fx::test::renderEachMode(chain.value(), input, how, [&](PassMode mode, const RenderResult& r) {
      const fx::ref::BloomResult ref =
          fx::ref::bloom(fx::ref::toDouble(r.input), withPath(p, quality), true);
      const double tol =
          fp16Bound(p, ref.largestStored) +
          (isFast(quality) ? fastBound(p, ref.largestStored, bloomFilterStep(96)) : 0.0);
      const Diff d = fx::test::compareRef(r.output, ref.output);
      fx::test::reportDiff(std::string("bloom ") + quality + " fp16 " + fx::test::modeName(mode) +
                               " (tol " + std::to_string(tol) + ")",
                           d);
      CHECK(!d.nonFinite);
      CHECK_MESSAGE(d.maxAbs <= tol, quality << ": " << d.maxAbs << " > " << tol);
    });
  }
}

TEST_CASE("bloom: a 1x1 image of 1e6 saturates every level at 65504, never Inf") {
  // Sanitized to 65504, thresholded to 65503; each up step adds a level to an upsampled level,
  // 2 * 65503, which the up pass clamps to 65504 so rgba16f stores stay finite. The output is
  // 1e6 + intensity / levels * 65504.
  fx::Image input = fx::test::noiseImage(1, 1, 1);
  input.rgba = {1e6f, 1e6f, 1e6f, 1.0f};
  const BloomParams p{1.0, 0.5, 0.7, 8};  // threshold, knee, intensity, levels
  for (const char* quality : kQualities)
    for (bool fp32 : {true, false}) {
      auto chain = fx::test::chainFromText(
          bloomChainJson(p, quality), fp32 ? fx::test::fp32Options() : fx::effect::ExpandOptions{});
      REQUIRE(chain.ok());
      fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
        const fx::ref::BloomResult ref =
            fx::ref::bloom(fx::ref::toDouble(r.input), withPath(p, quality), !fp32);
        CHECK(ref.up.back().at(0, 0, 0) == 65504.0);
        const double expected = double(1e6f) + double(0.7f) / 8.0 * 65504.0;
        CHECK(ref.output.at(0, 0, 0) == doctest::Approx(expected).epsilon(1e-12));
        for (int c = 0; c < 3; ++c)
          CHECK_MESSAGE(double(r.output.pixel(0, 0)[c]) == doctest::Approx(expected).epsilon(1e-7),
                        quality << (fp32 ? " fp32" : " fp16"));
        CHECK(r.output.pixel(0, 0)[3] == 1.0f);
      });
    }
}

namespace {

// A dark image with single bright texels, on the border and inside: the worst case of a filter
// weight error (the whole spread of a tap is one texel's value).
fx::Image brightDots(int w, int h) {
  fx::Image img = fx::test::noiseImage(w, h, 9, 0.0f, 0.2f);
  for (auto [x, y] : {std::pair{0, 0}, {w - 1, h - 1}, {w / 2, h / 3}, {w / 3 + 1, h - 1}})
    for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = 1000.0f;
  return img;
}

}  // namespace

TEST_CASE("bloom: fast against exact on this GPU, within the bound of its filter") {
  // |fast - exact| <= |fast - ref| + |exact - ref|: fastBound with this GPU's e plus twice the
  // fp32 bound. On llvmpipe that is a few 1e-4 here, so misplaced taps (errors of the order of
  // the bloom itself) fail it; on hardware it is the 8-bit-weight bound.
  const BloomParams p{1.0, 0.5, 0.8, 6};  // threshold, knee, intensity, levels
  for (const fx::Image& input : {hdrNoise(128, 96, 4), brightDots(67, 45)}) {
    auto exact = fx::test::chainFromText(bloomChainJson(p, "exact"), fx::test::fp32Options());
    auto fast = fx::test::chainFromText(bloomChainJson(p, "fast"), fx::test::fp32Options());
    REQUIRE(exact.ok());
    REQUIRE(fast.ok());
    fx::test::forEachMode([&](PassMode mode) {
      auto a = fx::test::renderChain(exact.value(), input, mode);
      auto b = fx::test::renderChain(fast.value(), input, mode);
      REQUIRE_MESSAGE(a.ok(), fx::errorText(a));
      REQUIRE_MESSAGE(b.ok(), fx::errorText(b));
      const double s = fx::ref::bloom(fx::ref::toDouble(a->input), p).largestStored;
      const double tol = fastBound(p, s, bloomFilterStep(std::max(input.width, input.height))) +
                         2 * fp32Bound(p, s);
      const Diff d = fx::test::compare(
          b->output, [&](int x, int y, int c) { return double(a->output.pixel(x, y)[c]); });
      fx::test::reportDiff("bloom fast vs exact " + sizeName(input) + " " +
                               fx::test::modeName(mode) + " (tol " + std::to_string(tol) + ")",
                           d);
      CHECK(!d.nonFinite);
      CHECK_MESSAGE(d.maxAbs <= tol, sizeName(input) << ": " << d.maxAbs << " > " << tol);
    });
  }
}

TEST_CASE("bloom: the fast path's taps, modelled on the CPU, are the exact filters") {
  // With exact weights (bloomExactFilter) the 13 corner taps are the 2x2 means and the 4 tent
  // taps fold back into the 16 integer weights: the same numbers to double rounding. With the
  // pessimistic 8-bit model every fraction is a whole 1/256 step off, and the result must still
  // lie within fastBound(2^-8), the tolerance a hardware GPU gets above. Odd sizes and borders
  // included (brightDots).
  const BloomParams p{1.0, 0.5, 0.8, 6};  // threshold, knee, intensity, levels
  for (const fx::Image& input : {hdrNoise(128, 96, 4), brightDots(67, 45), hdrNoise(5, 3, 1)}) {
    const ImageD in = fx::ref::toDouble(input);
    const fx::ref::BloomResult exact = fx::ref::bloom(in, p);
    const fx::ref::BloomResult model = fx::ref::bloom(in, p, false, fx::ref::bloomExactFilter);
    const double same = fx::ref::maxAbsDiff(model.output, exact.output);
    CHECK_MESSAGE(same <= 1e-12 * (1 + exact.largestStored), same);
    const fx::ref::BloomResult hw = fx::ref::bloom(in, p, false, fx::ref::bloomTruncatedFilter8);
    const double worst = fx::ref::maxAbsDiff(hw.output, exact.output);
    const double bound = fastBound(p, exact.largestStored, std::ldexp(1.0, -8));
    fx::test::reportDiff("bloom 8-bit model vs exact " + sizeName(input) + " (S " +
                             std::to_string(exact.largestStored) + ", bound " +
                             std::to_string(bound) + ")",
                         {worst, 0, 0, 0, 0, false});
    CHECK(worst > 0.0);  // the model does move the result
    CHECK_MESSAGE(worst <= bound, worst << " > " << bound);
  }
}

TEST_CASE(
    "bloom: quality defaults to fast, and the post-processing chain looks the same with exact") {
  // The post-processing chain (assets/chains/bench/post_default.json: bloom, grade, tint and
  // tonemap, the default chain before the scene-buffer effects) on its input image, rgba8 sRGB
  // out, with bloom's default quality and with "exact" set. On llvmpipe the bloom differs by ~1e-6,
  // so the 8-bit picture may differ by one rounding step at most; on hardware, see below.
  const std::string path = fx::test::repoPath("assets/chains/bench/post_default.json");
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  std::string exactText = text.str();
  const std::string levels = "\"levels\": 5}";
  const size_t at = exactText.find(levels);
  REQUIRE(at != std::string::npos);
  exactText.replace(at, levels.size(), "\"levels\": 5, \"quality\": \"exact\"}");
  const std::vector<std::string> effects{fx::test::repoPath("effects")};
  auto fast = fx::effect::loadAndExpandChain(fx::effect::ChainSource::file(path), effects);
  auto exact =
      fx::effect::loadAndExpandChain(fx::effect::ChainSource::text(exactText, path), effects);
  REQUIRE_MESSAGE(fast.ok(), fx::errorText(fast));
  REQUIRE_MESSAGE(exact.ok(), fx::errorText(exact));
  auto quality = [](const fx::effect::ExpandedChain& c) {
    const fx::effect::PassProgram* prog = fx::test::findProgram(c, "bloom/down[0]");
    REQUIRE(prog != nullptr);
    for (const auto& u : prog->uniforms)
      if (u.name == "quality") return int(u.v[0]);
    return -1;
  };
  CHECK(quality(fast.value()) == 1);  // QUALITY_FAST
  CHECK(quality(exact.value()) == 0);
  auto image = fx::loadImage(fast->inputImage, fx::ColorSpace::srgb_to_linear);
  REQUIRE_MESSAGE(image.ok(), fx::errorText(image));
  // On hardware, bloom's linear output of this picture moves, relative to the value (floor
  // 0.01), by at most 2^-9 in the optimistic 8-bit model (1/2 exact, the tent's fractions
  // rounded) and 2^-6 in the pessimistic one (every fraction a whole 1/256 step off); measured
  // about 0.11% and 0.97%. The grade, tint, ACES Hill and sRGB encoding scale a relative change
  // by about 1 (the tone curve and sRGB by at most 1, contrast and saturation 1.05 by about
  // that), so the 8-bit picture moves by at most 1 step in the first case and 5 in the second,
  // at its worst pixel (the median pixel moves by 1e-5 to 1e-4 of its value).
  const BloomParams defaults{1.0, 0.5, 0.35, 5};  // as in post_default.json
  const ImageD in = fx::ref::toDouble(image.value());
  const ImageD ref = fx::ref::bloom(in, defaults).output;
  struct Model {
    const char* name;
    fx::ref::BloomFilter filter;
    double bound;
  };
  for (const Model& m : {Model{"rounded", fx::ref::bloomRoundedFilter8, std::ldexp(1.0, -9)},
                         Model{"truncated", fx::ref::bloomTruncatedFilter8, std::ldexp(1.0, -6)}}) {
    const ImageD hw = fx::ref::bloom(in, defaults, false, m.filter).output;
    double rel = 0.0;
    for (size_t k = 0; k < ref.rgba.size(); ++k)
      if (k % 4 != 3)
        rel = std::max(rel,
                       std::abs(hw.rgba[k] - ref.rgba[k]) / std::max(std::abs(ref.rgba[k]), 0.01));
    fx::test::reportDiff(
        std::string("post_default chain, bloom's ") + m.name + " 8-bit model, relative",
        {rel, 0, 0, 0, 0, false});
    CHECK_MESSAGE(rel <= m.bound, m.name << ": " << rel << " > " << m.bound);
  }
  const double steps = fx::test::isLlvmpipe() ? 1.0 : 5.0;
  fx::test::forEachMode([&](PassMode mode) {
    auto a = fx::test::renderChain(exact.value(), image.value(), mode);
    auto b = fx::test::renderChain(fast.value(), image.value(), mode);
    REQUIRE_MESSAGE(a.ok(), fx::errorText(a));
    REQUIRE_MESSAGE(b.ok(), fx::errorText(b));
    const Diff d = fx::test::compare(
        b->output, [&](int x, int y, int c) { return double(a->output.pixel(x, y)[c]); }, 3);
    fx::test::reportDiff("post_default chain fast vs exact " + fx::test::modeName(mode), d);
    CHECK_MESSAGE(d.maxAbs <= steps / 255.0 + 1e-6, d.maxAbs * 255 << " steps");
  });
}
