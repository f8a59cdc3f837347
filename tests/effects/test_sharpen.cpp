// sharpen against tests/reference/sharpen.h, on the GPU in compute and fragment modes: the
// unsharp mask (whose blur is gaussian_blur's shader, borrowed through the format) and the
// contrast-adaptive sharpen.
#include "tests/reference/sharpen.h"

#include "tests/effects/effect_harness.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/expanded_lookup.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::test::RenderResult;

const double kUlp = std::ldexp(1.0, -24);  // fp32 unit roundoff

std::string sharpenChainJson(const std::string& method, double amount, double radius,
                             const std::string& format = "rgba32f") {
  return fx::test::oneEffectChain("sharpen",
                                  "\"method\": \"" + method +
                                      "\", \"amount\": " + std::to_string(amount) +
                                      ", \"radius\": " + std::to_string(radius),
                                  format);
}

// The unsharp mask's fp32 error bound for inputs of magnitude <= m. The blur is
// gaussian_blur's: each of its two passes sums 2r + 1 products of weights (themselves rounded
// to float) and values <= m, so e_blur <= 2 (2r + 2) u m. The combine x + a (x - b) takes three
// roundings of values <= (1 + 2a) m and scales e_blur by a. A factor 2 covers fused and
// reordered arithmetic.
double unsharpTol(double sigma, double amount, double m) {
  const int r = int(fx::ref::gaussianWeights(sigma).size()) - 1;
  const double blur = 2.0 * (2 * r + 2) * kUlp * m;
  return 2.0 * (amount * blur + 3.0 * kUlp * (1.0 + 2.0 * amount) * m);
}

// CAS's fp32 error bound for inputs of magnitude <= m: |w| <= 1/5 and the cross sums four values,
// so the numerator c + w * cross stays below 2m and its ~8 roundings (three adds of the cross,
// the ratio, the square root and the weight, the multiply-add) cost <= 8 u 2m; dividing by
// 1 + 4w >= 1/5 multiplies that by at most 5, and the weight's own relative error (<= 3u) moves
// the result by at most |dw| (4m) 25 = 300 u m. Together <= 380 u m; 512 u m with margin.
double casTol(double m) { return 512.0 * kUlp * m; }

// `hard`: the input holds 1e6 among values near 1, and a bound scaled by max |input| would be
// loose for the ordinary pixels. Rounding errors are relative to the magnitudes summed, so the
// bound for m = 1 is taken both as absolute and as relative to the result.
void checkSharpenAgainstReference(const fx::Image& input, const std::string& method, double amount,
                                  double radius, bool hard = false) {
  auto chain =
      fx::test::chainFromText(sharpenChainJson(method, amount, radius), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(chain.value(), input, [&](PassMode mode, const RenderResult& r) {
    const ImageD in = fx::ref::toDouble(r.input);
    const double m = hard ? 1.0 : fx::ref::maxAbs(in);
    const bool cas = method == "cas";
    const ImageD ref =
        cas ? fx::ref::casSharpen(in, amount) : fx::ref::unsharpMask(in, radius, amount);
    const double tol = cas ? casTol(m) : unsharpTol(radius, amount, m);
    const std::string what = method + " amount " + std::to_string(amount) + " radius " +
                             std::to_string(radius) + " " + std::to_string(input.width) + "x" +
                             std::to_string(input.height) + " " + fx::test::modeName(mode);
    CHECK_MESSAGE(fx::test::checkNear(r.output, ref, tol, hard ? tol : 0.0, what) == 0, what);
  });
}

}  // namespace

TEST_CASE("sharpen: unsharp mask matches the reference in both modes (fp32)") {
  // Noise in [-1, 2): every pixel differs from its neighbours, negatives included, so a wrong
  // weight, tap, border or the floor at min(x, 0) shows.
  const fx::Image input = fx::test::noiseImage(71, 45, 5, -1.0f, 2.0f);
  for (auto [amount, radius] : {std::pair{0.6, 1.0}, {2.5, 3.5}, {4.0, 0.4}})
    checkSharpenAgainstReference(input, "unsharp", amount, radius);
}

TEST_CASE("sharpen: contrast-adaptive sharpen matches the reference in both modes (fp32)") {
  // Mostly positive noise (the adaptation is sqrt(min / max)) with some negatives, where the
  // weight must fall to 0; amounts below, at and above 1 (which acts as 1).
  const fx::Image input = fx::test::noiseImage(64, 47, 9, -0.1f, 1.5f);
  for (double amount : {0.3, 1.0, 3.0}) checkSharpenAgainstReference(input, "cas", amount, 1.0);
}

TEST_CASE("sharpen: CAS sharpens a flat area fully and an area spanning to black not at all") {
  // The trap of the adaptation: on a flat grey (min = max) a single brighter pixel is a detail
  // and gets the full lobe; next to a black pixel (min = 0) nothing changes.
  fx::Image img = fx::test::noiseImage(9, 9, 1);
  for (size_t k = 0; k < img.rgba.size(); ++k) img.rgba[k] = k % 4 == 3 ? 1.0f : 0.5f;
  img.pixel(4, 4)[0] = 0.6f;  // a detail on flat grey
  img.pixel(1, 1)[1] = 0.0f;  // black in green
  auto chain = fx::test::chainFromText(sharpenChainJson("cas", 1.0, 1.0), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::renderEachMode(chain.value(), img, [&](PassMode, const RenderResult& r) {
    // amp = sqrt(0.5 / 0.6), w = -amp / 5: the detail grows to (0.6 + 2w) / (1 + 4w).
    const double amp = std::sqrt(0.5 / 0.6), w = -0.2 * amp;
    CHECK(r.output.pixel(4, 4)[0] == doctest::Approx((0.6 + 4 * w * 0.5) / (1 + 4 * w)));
    CHECK(r.output.pixel(4, 4)[0] > 0.6f);
    CHECK(r.output.pixel(1, 2)[1] == 0.5f);  // min 0 in its 3x3: unchanged
    CHECK(r.output.pixel(1, 1)[1] == 0.0f);
  });
}

TEST_CASE("sharpen: amount 0 (both methods) and radius 0 (unsharp) are the identity, exactly") {
  fx::Image input = fx::test::withHardValues(fx::test::noiseImage(41, 37, 3, -5.0f, 5.0f));
  for (const char* method : {"unsharp", "cas"}) {
    CAPTURE(method);
    auto chain =
        fx::test::chainFromText(sharpenChainJson(method, 0.0, 2.0), fx::test::fp32Options());
    REQUIRE(chain.ok());
    fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
      CHECK(r.output.rgba.size() == r.input.rgba.size());
      for (size_t k = 0; k < r.input.rgba.size(); ++k) {
        const float a = r.output.rgba[k], b = r.input.rgba[k];
        CHECK_MESSAGE((a == b || (std::isnan(a) && std::isnan(b))), k << ": " << a << " " << b);
      }
    });
  }
  // Radius 0: the borrowed Gaussian is the single weight 1, so x - blur(x) is exactly 0.
  auto chain =
      fx::test::chainFromText(sharpenChainJson("unsharp", 4.0, 0.0), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::checkIdentity(chain.value(), fx::test::noiseImage(41, 37, 4, -5.0f, 5.0f));
}

TEST_CASE("sharpen: NaN, Inf, 1e6, negatives and alpha 0 stay where they are (both methods)") {
  // The reference keeps non-finite pixels and unsharpens nothing whose blur is non-finite; CAS
  // counts non-finite neighbours as the centre. So exactly the planted NaN and Inf channels are
  // non-finite in the output, and 1e6 sharpens like any value (tolerances scale with it).
  const fx::Image input = fx::test::withHardValues(fx::test::noiseImage(48, 40, 8, 0.0f, 1.0f));
  checkSharpenAgainstReference(input, "unsharp", 1.5, 1.5, true);
  checkSharpenAgainstReference(input, "cas", 1.0, 1.0, true);
  auto chain =
      fx::test::chainFromText(sharpenChainJson("unsharp", 1.5, 1.5), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
    int nonFinite = 0;
    for (float v : r.output.rgba) nonFinite += !std::isfinite(v);
    CHECK(nonFinite == 3);  // NaN, +Inf, -Inf
    CHECK(r.output.pixel(33, 6)[3] == 0.0f);
    // The dark side of the halo around 1e6 stops at 0 instead of going to about -1e5.
    CHECK(r.output.pixel(31, 30)[0] >= 0.0f);
  });
}

TEST_CASE("sharpen: 1x1 and odd sizes (clamp-to-edge)") {
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {1, 17}, {67, 33}}) {
    const fx::Image input = fx::test::noiseImage(w, h, uint32_t(w * 31 + h), 0.0f, 3.0f);
    checkSharpenAgainstReference(input, "unsharp", 1.0, 4.0);
    checkSharpenAgainstReference(input, "cas", 0.7, 1.0);
  }
}

TEST_CASE("sharpen: native rgba16f pipeline within the fp16 round-toward-zero bound") {
  // blur_h, blur_v and the output are rgba16f stores that truncate, and the reference truncates
  // at the same three; what remains is fp32 and double landing on different sides of an fp16
  // step, <= 1 ulp = 2^-10 m per store. blur_h's error passes through blur_v (weights sum to 1),
  // so the blur is off by <= 2 ulps, which the combine scales by the amount a; the output store
  // adds 1 ulp of the result, which is <= (1 + 2a) m. Total (1 + 4a) ulps: 4 for a = 0.6.
  const fx::Image input = fx::test::noiseImage(80, 61, 13, 0.0f, 4.0f);
  auto chain = fx::test::chainFromText(sharpenChainJson("unsharp", 0.6, 2.0, "rgba16f"));
  REQUIRE(chain.ok());
  fx::test::checkFp16Pipeline(chain.value(), input, "unsharp", 4, [](const ImageD& in) {
    return fx::ref::store(fx::ref::unsharpMask(in, 2.0, 0.6, true), true);
  });
}
