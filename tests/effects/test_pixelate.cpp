// pixelate against tests/reference/pixelate.h: block means anchored at the top-left pixel.
#include "tests/reference/pixelate.h"

#include "tests/effects/effect_harness.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::test::Diff;
using fx::test::RenderResult;

std::string pixelateChainJson(int size, const std::string& format = "rgba32f") {
  return fx::test::oneEffectChain("pixelate", "\"pixel_size\": " + std::to_string(size), format);
}

// fp32, both modes, against the direct 2D block mean. Also: every pixel of a block holds the
// same value, bit for bit (each pass sums the same texels in the same order for all of them).
void checkPixelateFp32(const fx::Image& input, int size) {
  auto chain = fx::test::chainFromText(pixelateChainJson(size), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  const std::string what = std::to_string(input.width) + "x" + std::to_string(input.height) + " s" +
                           std::to_string(size);
  fx::test::renderEachMode(chain.value(), input, [&](PassMode mode, const RenderResult& r) {
    const ImageD ref = fx::ref::pixelateDirect(fx::ref::toDouble(r.input), size);
    const Diff d = fx::test::compareRef(r.output, ref);
    fx::test::reportDiff("pixelate " + what + " " + fx::test::modeName(mode), d);
    // Means of at most 64 values in [-1, 2): fp32 sums are good to ~1e-6; 1e-4 is the blur bound.
    CHECK_MESSAGE(d.maxAbs <= 1e-4, what << ": " << d.maxAbs << " at " << d.x << "," << d.y);
    int uneven = 0;
    for (int y = 0; y < input.height; ++y)
      for (int x = 0; x < input.width; ++x)
        for (int c = 0; c < 4; ++c)
          uneven += r.output.pixel(x, y)[c] != r.output.pixel(x / size * size, y / size * size)[c];
    CHECK_MESSAGE(uneven == 0, what);
  });
}

}  // namespace

TEST_CASE("pixelate: block means match the reference in both modes (fp32)") {
  const fx::Image input = fx::test::noiseImage(96, 80, 51, -1.0f, 2.0f);
  for (int size : {2, 8, 13}) checkPixelateFp32(input, size);
}

TEST_CASE("pixelate: pixel_size 1 is the identity, exactly") {
  const fx::Image input = fx::test::noiseImage(67, 33, 52, -1.0f, 2.0f);
  auto chain = fx::test::chainFromText(pixelateChainJson(1), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::checkIdentity(chain.value(), input);
}

TEST_CASE(
    "pixelate: odd sizes, partial blocks at the right and bottom, blocks bigger than the image") {
  // 67x33 in 8-blocks: the last column of blocks is 3 wide, the last row 1 high; 3x5 in
  // 4-blocks: 3x4 and 3x1; a 1x1 image in 8-blocks is itself.
  checkPixelateFp32(fx::test::noiseImage(67, 33, 53, -1.0f, 2.0f), 8);
  checkPixelateFp32(fx::test::noiseImage(3, 5, 54, -1.0f, 2.0f), 4);
  checkPixelateFp32(fx::test::noiseImage(3, 5, 55, -1.0f, 2.0f), 64);
  checkPixelateFp32(fx::test::noiseImage(1, 1, 56, -1.0f, 2.0f), 8);
}

TEST_CASE("pixelate: blocks start at the top-left pixel of the image") {
  // A 5x5 image in 4-blocks: the full block is the top-left one (image rows 0..3), whatever GL's
  // bottom-up rows are.
  fx::Image input = fx::test::noiseImage(5, 5, 1);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 4; ++c) input.pixel(x, y)[c] = float(x + 10 * y);
  auto chain = fx::test::chainFromText(pixelateChainJson(4), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::renderEachMode(chain.value(), input, [](PassMode, const RenderResult& r) {
    CHECK(r.output.pixel(0, 0)[0] == doctest::Approx(1.5 + 15.0));  // mean x 1.5, mean y 1.5
    CHECK(r.output.pixel(4, 0)[0] == doctest::Approx(4.0 + 15.0));  // a 1-wide block
    CHECK(r.output.pixel(0, 4)[0] == doctest::Approx(1.5 + 40.0));  // a 1-high block
    CHECK(r.output.pixel(4, 4)[0] == doctest::Approx(44.0));
  });
}

TEST_CASE("pixelate: rgba8 output within 1 LSB") {
  const fx::Image input = fx::test::noiseImage(64, 48, 57, 0.0f, 1.0f);
  auto chain = fx::test::chainFromText(pixelateChainJson(5, "rgba8"), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::checkRgba8(chain.value(), input, "pixelate",
                       [](const ImageD& in) { return fx::ref::pixelateDirect(in, 5); });
}

TEST_CASE("pixelate: native rgba16f pipeline within the fp16 round-toward-zero bound") {
  // rgba16f input, row-mean intermediate and output: two truncating stores, emulated by the
  // reference; what is left is at most 1 ulp (2^-10 |v|) per store where fp32 and double fall on
  // different sides of an fp16 step, and a mean passes it on undamped: 2 * 2^-10 * max |input|.
  const fx::Image input = fx::test::noiseImage(70, 45, 58, 0.0f, 3.0f);
  auto chain = fx::test::chainFromText(pixelateChainJson(6, "rgba16f"));
  REQUIRE(chain.ok());
  fx::test::checkFp16Pipeline(chain.value(), input, "pixelate", 2, [](const ImageD& in) {
    return fx::ref::store(fx::ref::pixelate(in, 6, true), true);
  });
}
