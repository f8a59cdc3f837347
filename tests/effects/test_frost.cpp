// frost against tests/reference/frost.h, which samples the same assets/textures/noise.png.
#include "tests/reference/frost.h"

#include "tests/effects/effect_harness.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::FrostParams;
using fx::ref::ImageD;
using fx::test::Diff;
using fx::test::RenderResult;

std::string frostChainJson(const FrostParams& p, const std::string& format = "rgba32f") {
  return fx::test::oneEffectChain("frost",
                                  "\"frequency\": " + std::to_string(p.frequency) +
                                      ", \"amount\": " + std::to_string(p.amount) +
                                      ", \"blur\": " + std::to_string(p.blur),
                                  format);
}

const fx::Image& noise() {
  static const fx::Image img = [] {
    auto n = fx::loadImage(fx::test::repoPath("assets/textures/noise.png"), fx::ColorSpace::raw);
    REQUIRE_MESSAGE(n.ok(), fx::errorText(n));
    return n.value();
  }();
  return img;
}

std::string describeFrostCase(const fx::Image& in, const FrostParams& p) {
  return std::to_string(in.width) + "x" + std::to_string(in.height) + " f" +
         std::to_string(p.frequency) + " a" + std::to_string(p.amount) + " b" +
         std::to_string(p.blur);
}

void checkFrostFp32(const fx::Image& input, const FrostParams& p, double tol) {
  auto chain = fx::test::chainFromText(frostChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(chain.value(), input, [&](PassMode mode, const RenderResult& r) {
    CHECK(r.passes.size() == 2);
    const ImageD ref = fx::ref::frost(fx::ref::toDouble(r.input), noise(), p);
    const Diff d = fx::test::compareRef(r.output, ref);
    fx::test::reportDiff("frost " + describeFrostCase(input, p) + " " + fx::test::modeName(mode),
                         d);
    CHECK(!d.nonFinite);
    CHECK_MESSAGE(d.maxAbs <= tol, describeFrostCase(input, p)
                                       << ": " << d.maxAbs << " at " << d.x << "," << d.y);
  });
}

}  // namespace

TEST_CASE("frost: the noise texels survive the rgba16f upload as exact k / 255") {
  // k / 255 is not a binary fraction (only k = 0 and 255 are exact in fp16), so the uploaded
  // noise differs from the PNG by up to 2^-11 relative; the shader rounds it back to k / 255.
  // Check that on this GPU's upload path, for every texel of the real noise texture.
  // Texture assets and rgba16f imports share gl::createTexture: read the upload back through an
  // import.
  const fx::Image& n = noise();
  auto chain = fx::test::chainFromText(R"({"effects": [], "output_format": "rgba32f"})");
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  auto r =
      fx::test::renderChain(chain.value(), n, PassMode::compute, 1, fx::graph::Format::rgba16f);
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  const fx::Image& up = r->input;
  int inexact = 0, wrong = 0;
  for (size_t k = 0; k < n.rgba.size(); ++k) {
    const double png = std::round(double(n.rgba[k]) * 255.0);
    inexact += double(up.rgba[k]) != double(n.rgba[k]);
    wrong += std::floor(double(up.rgba[k]) * 255.0 + 0.5) != png;
  }
  CHECK(inexact > 0);  // the rounding is real, so undoing it matters
  CHECK(wrong == 0);
}

TEST_CASE("frost: matches the reference in both modes (fp32, 1e-4 absolute)") {
  // The noise coordinate is integer math and the noise texels are exact k / 255, so the only
  // differences are fp32 roundings of the bilinear weights and the offset (~1e-7 of `amount`
  // pixels) times the image gradient (noise: up to ~1 per pixel), and of the box sum.
  const fx::Image input = fx::test::noiseImage(96, 80, 41);
  checkFrostFp32(input, {2.0, 2.0, 1}, 1e-4);
  checkFrostFp32(input, {0.37, 5.5, 0}, 1e-4);  // 0.37 rounds to 95 / 256
  checkFrostFp32(input, {3.3, 1.0, 2}, 1e-4);
}

TEST_CASE("frost: odd sizes, offsets reaching past the borders (clamp-to-edge)") {
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {67, 33}})
    checkFrostFp32(fx::test::noiseImage(w, h, uint32_t(3 * w + h)), {1.5, 3.0, 1}, 1e-4);
}

TEST_CASE("frost: the noise really moves pixels, and amount 0 with blur 0 is the identity") {
  const fx::Image input = fx::test::noiseImage(64, 64, 8);
  // Reference side: with amount 2 the distortion is far from the plain blur.
  const ImageD in = fx::ref::toDouble(input);
  const ImageD moved = fx::ref::frost(in, noise(), {2.0, 2.0, 0});
  double change = 0.0;
  for (size_t k = 0; k < in.rgba.size(); ++k)
    change = std::max(change, std::abs(moved.rgba[k] - in.rgba[k]));
  CHECK(change > 0.1);
  // GPU side: no offset and no blur must give the input back exactly (bilinear weight 0).
  auto chain = fx::test::chainFromText(frostChainJson({2.0, 0.0, 0}), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::checkIdentity(chain.value(), input);
}

TEST_CASE("frost: native rgba16f pipeline within the fp16 round-toward-zero bound") {
  // rgba16f input, distort intermediate and output: two truncating stores, emulated by the
  // reference. Bound (checkFp16Pipeline's derivation): 2 * 2^-10 * M, M = max |input| (bilinear
  // reads and means never exceed it).
  const fx::Image input = fx::test::noiseImage(70, 52, 12, 0.0f, 3.0f);
  const FrostParams p{2.0, 2.0, 1};
  auto chain = fx::test::chainFromText(frostChainJson(p, "rgba16f"));
  REQUIRE(chain.ok());
  fx::test::checkFp16Pipeline(chain.value(), input, "frost", 2, [&](const ImageD& in) {
    return fx::ref::store(fx::ref::frost(in, noise(), p, true), true);
  });
}
