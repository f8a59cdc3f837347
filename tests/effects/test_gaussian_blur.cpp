// gaussian_blur against tests/reference/blur.h, on the GPU in compute and fragment modes.
#include "tests/reference/blur.h"

#include "tests/effects/effect_harness.h"
#include "tests/expanded_lookup.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::test::Diff;
using fx::test::RenderResult;

std::string gaussianBlurChainJson(double sigma, const std::string& format = "rgba32f") {
  return fx::test::oneEffectChain("gaussian_blur", "\"sigma\": " + std::to_string(sigma), format);
}

// Renders the fp32 chain in both modes and checks every pixel (borders included) against the
// reference within `tol` absolute.
void checkGaussianBlurFp32(const fx::Image& input, double sigma, double tol) {
  auto chain = fx::test::chainFromText(gaussianBlurChainJson(sigma), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(chain.value(), input, [&](PassMode mode, const RenderResult& r) {
    CHECK(r.passes.size() == 2);
    const ImageD ref = fx::ref::gaussianBlur(fx::ref::toDouble(r.input), sigma);
    const Diff d = fx::test::compareRef(r.output, ref);
    fx::test::reportDiff("gaussian sigma " + std::to_string(sigma) + " " +
                             std::to_string(input.width) + "x" + std::to_string(input.height) +
                             " " + fx::test::modeName(mode),
                         d);
    CHECK(!d.nonFinite);
    CHECK_MESSAGE(d.maxAbs <= tol,
                  "sigma " << sigma << ": max error " << d.maxAbs << " at " << d.x << "," << d.y);
  });
}

}  // namespace

TEST_CASE("gaussian_blur: matches the reference in both modes (fp32, 1e-4 absolute)") {
  // Noise in [-1, 2): every pixel differs from its neighbours, so a wrong weight, tap or border
  // shows. The reference sums in double; fp32 rounds each of at most 2 * 43 + 2 products.
  const fx::Image input = fx::test::noiseImage(97, 64, 7, -1.0f, 2.0f);
  for (double sigma : {0.6, 2.5, 7.0}) checkGaussianBlurFp32(input, sigma, 1e-4);
}

TEST_CASE("gaussian_blur: the reference's weights are the engine's") {
  // The engine computes the weights too (computed uniform); both must agree on the radius and
  // on every weight, or the GPU result would be compared with a different kernel.
  for (double sigma : {0.0, 1e-6, 1e-3, 0.3, 1.0, 2.5, 20.0}) {
    const std::vector<double> w = fx::ref::gaussianWeights(sigma);
    auto chain = fx::test::chainFromText(gaussianBlurChainJson(sigma));
    REQUIRE(chain.ok());
    const fx::effect::PassProgram* h = fx::test::findProgram(chain.value(), "gaussian_blur/h");
    REQUIRE(h != nullptr);
    for (const fx::effect::UniformValue& u : h->uniforms) {
      if (u.name == "gauss_radius") CHECK(int(u.v[0]) == int(w.size()) - 1);
      if (u.name != "gauss_weights") continue;
      for (size_t k = 0; k < u.array.size(); ++k)
        CHECK(double(u.array[k]) == doctest::Approx(k < w.size() ? w[k] : 0.0).epsilon(1e-7));
    }
  }
}

TEST_CASE("gaussian_blur: a constant image stays constant to 1e-6") {
  // The weights sum to 1 in double; as floats the sum is off by ~1e-7, and fp32 accumulation
  // adds a few ulps: far inside 1e-6 for values near 1.
  fx::Image input = fx::test::noiseImage(64, 48, 1);
  for (size_t k = 0; k < input.rgba.size(); ++k) input.rgba[k] = k % 4 == 3 ? 1.0f : 0.7f;
  for (double sigma : {1.0, 5.0, 20.0}) {
    auto chain = fx::test::chainFromText(gaussianBlurChainJson(sigma), fx::test::fp32Options());
    REQUIRE(chain.ok());
    fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
      const Diff d =
          fx::test::compare(r.output, [](int, int, int c) { return c == 3 ? 1.0 : double(0.7f); });
      fx::test::reportDiff("gaussian constant sigma " + std::to_string(sigma), d);
      CHECK_MESSAGE(d.maxAbs <= 1e-6, "sigma " << sigma << ": " << d.maxAbs);
    });
  }
}

TEST_CASE("gaussian_blur: sigma 0 and 1e-6 are the identity, exactly") {
  // Below 1e-3 the kernel is the single weight 1.0: a float multiply by 1 changes nothing.
  const fx::Image input = fx::test::noiseImage(67, 33, 3, -5.0f, 5.0f);
  for (double sigma : {0.0, 1e-6}) {
    CAPTURE(sigma);
    auto chain = fx::test::chainFromText(gaussianBlurChainJson(sigma), fx::test::fp32Options());
    REQUIRE(chain.ok());
    fx::test::checkIdentity(chain.value(), input);
  }
}

TEST_CASE("gaussian_blur: 1x1 and odd sizes, kernels wider than the image (clamp-to-edge)") {
  // With sigma 20 the radius (60) dwarfs a 3x5 image: almost every tap reads a clamped border
  // pixel, which is what the reference's clamp-to-edge must reproduce.
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {67, 33}, {1, 64}}) {
    const fx::Image input = fx::test::noiseImage(w, h, uint32_t(w * 100 + h), 0.0f, 4.0f);
    for (double sigma : {1.5, 20.0}) checkGaussianBlurFp32(input, sigma, 1e-4);
  }
}

TEST_CASE("gaussian_blur: native rgba16f pipeline within the fp16 round-toward-zero bound") {
  // Input, the h intermediate and the output are rgba16f. Each store truncates: the error of one
  // store is below 1 ulp, at most 2^-10 of the value. The reference truncates at the same two
  // stores, so what remains is where fp32 and double land on different sides of an fp16 step: at
  // most 1 ulp per store. The v pass averages h with weights summing to 1, so an h error of
  // 2^-10 M passes through undamped. Bound: 2 stores * 2^-10 * M, M = max |input| = 4.
  const fx::Image input = fx::test::noiseImage(80, 61, 11, 0.0f, 4.0f);
  const double sigma = 3.0;
  auto chain = fx::test::chainFromText(gaussianBlurChainJson(sigma, "rgba16f"));
  REQUIRE(chain.ok());
  fx::test::checkFp16Pipeline(
      chain.value(), input, "gaussian", 2,
      [&](const ImageD& in) {
        return fx::ref::store(fx::ref::gaussianBlur(in, sigma, true), true);
      },
      [&](const RenderResult& r, const ImageD& in) {
        // Without the truncation the reference would be above the GPU almost everywhere: the GPU
        // result must never exceed the exact (untruncated) one by more than fp32 noise.
        const ImageD exact = fx::ref::gaussianBlur(in, sigma);
        double above = 0.0;
        for (int y = 0; y < in.height; ++y)
          for (int x = 0; x < in.width; ++x)
            for (int c = 0; c < 4; ++c)
              above = std::max(above, double(r.output.pixel(x, y)[c]) - exact.at(x, y, c));
        CHECK_MESSAGE(above <= 1e-5, "fp16 stores should truncate (round toward zero): " << above);
      });
}
