// box_blur against tests/reference/blur.h: the repeat feature applies the box k times.
#include "tests/effects/effect_harness.h"
#include "tests/reference/blur.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::test::Diff;
using fx::test::RenderResult;

std::string boxBlurChainJson(int radius, int iterations, const std::string& format = "rgba32f") {
  return fx::test::oneEffectChain(
      "box_blur",
      "\"radius\": " + std::to_string(radius) + ", \"iterations\": " + std::to_string(iterations),
      format);
}

}  // namespace

TEST_CASE("box_blur: k iterations match the reference in both modes (fp32, 1e-4 absolute)") {
  // fp32 sums of at most 49 taps per pass, three passes: a few 1e-7 for values in [-1, 2).
  const fx::Image input = fx::test::noiseImage(96, 80, 21, -1.0f, 2.0f);
  for (const auto& item : {std::pair{1, 1}, {1, 3}, {3, 2}}) {
    const auto& radius = std::get<0>(item);
    const auto& iterations = std::get<1>(item);
    auto chain =
        fx::test::chainFromText(boxBlurChainJson(radius, iterations), fx::test::fp32Options());
    REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
    // One pass per iteration, each reading the previous one (the first reads the input).
    REQUIRE(chain->programs.size() == size_t(iterations));
    for (int i = 1; i < iterations; ++i)
      CHECK(chain->programs[size_t(i)].samplers[0].resource ==
            "box_blur/box[" + std::to_string(i - 1) + "]");
    fx::test::renderEachMode(chain.value(), input, [&](PassMode mode, const RenderResult& r) {
      CHECK(r.passes.size() == size_t(iterations));
      const ImageD ref = fx::ref::boxBlur(fx::ref::toDouble(r.input), radius, iterations);
      const Diff d = fx::test::compareRef(r.output, ref);
      fx::test::reportDiff("box r" + std::to_string(radius) + " k" + std::to_string(iterations) +
                               " " + fx::test::modeName(mode),
                           d);
      CHECK_MESSAGE(d.maxAbs <= 1e-4, "r" << radius << " k" << iterations << ": " << d.maxAbs
                                          << " at " << d.x << "," << d.y);
    });
  }
}

TEST_CASE("box_blur: radius 0 is the identity, exactly") {
  const fx::Image input = fx::test::noiseImage(67, 33, 4, -3.0f, 3.0f);
  auto chain = fx::test::chainFromText(boxBlurChainJson(0, 3), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::checkIdentity(chain.value(), input);
}

TEST_CASE("box_blur: 1x1 and odd sizes (clamp-to-edge)") {
  // Radius 4 on a 3x5 image: every square reaches past the borders on all sides.
  for (const auto& item : {std::pair{1, 1}, {3, 5}, {67, 33}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    const fx::Image input = fx::test::noiseImage(w, h, uint32_t(w + 7 * h), 0.0f, 1.0f);
    auto chain = fx::test::chainFromText(boxBlurChainJson(4, 2), fx::test::fp32Options());
    REQUIRE(chain.ok());
    fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
      const Diff d =
          fx::test::compareRef(r.output, fx::ref::boxBlur(fx::ref::toDouble(r.input), 4, 2));
      fx::test::reportDiff("box " + std::to_string(w) + "x" + std::to_string(h), d);
      CHECK_MESSAGE(d.maxAbs <= 1e-4, w << "x" << h << ": " << d.maxAbs);
    });
  }
}

TEST_CASE("box_blur: rgba8 output within 1 LSB") {
  // fp32 intermediates, the last pass writes rgba8 (checkRgba8 says why 1 LSB).
  const fx::Image input = fx::test::noiseImage(64, 64, 5, 0.0f, 1.0f);
  auto chain = fx::test::chainFromText(boxBlurChainJson(2, 2, "rgba8"), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::checkRgba8(chain.value(), input, "box",
                       [](const ImageD& in) { return fx::ref::boxBlur(in, 2, 2); });
}

TEST_CASE("box_blur: native rgba16f pipeline within the fp16 round-toward-zero bound") {
  // Three iterations: box[0] and box[1] are rgba16f intermediates and the output is rgba16f, so
  // three truncating stores, emulated by the reference. Bound (checkFp16Pipeline's
  // derivation): 3 * 2^-10 * M, M = max |input|.
  const fx::Image input = fx::test::noiseImage(72, 50, 9, 0.0f, 2.0f);
  auto chain = fx::test::chainFromText(boxBlurChainJson(2, 3, "rgba16f"));
  REQUIRE(chain.ok());
  fx::test::checkFp16Pipeline(chain.value(), input, "box", 3, [](const ImageD& in) {
    return fx::ref::store(fx::ref::boxBlur(in, 2, 3, true), true);
  });
}
