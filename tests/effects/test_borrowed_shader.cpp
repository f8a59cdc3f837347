// A borrowed shader runs with the borrowing effect's parameters and defines, in both modes
// (docs/effect-format.md, "Borrowing another effect's shader"; fixtures in tests/effect/reuse/).
#include "tests/effects/effect_harness.h"

TEST_CASE("borrowed shader: tests/effect/reuse's user runs base's scale.glsl with its own gain") {
  // user: pass rgb scales rgb by user's gain 0.5 (base's default would be 2), pass alpha scales
  // alpha by 0.5 (its own define). Multiplying by 0.5 is exact in fp32.
  // fp32 intermediates, so the pass between the two is exact too.
  const std::string dir = fx::test::repoPath("tests/effect/reuse/effects");
  fx::effect::ExpandOptions fp32;
  fp32.fp32 = true;
  auto chain = fx::effect::loadAndExpandChain(
      fx::effect::ChainSource::text(
          R"({"effects": [{"effect": "user"}], "output_format": "rgba32f"})", "borrow.json"),
      {dir}, fp32);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  const fx::Image input = fx::test::noiseImage(13, 7, 2, -2.0f, 2.0f);
  fx::test::renderEachMode(chain.value(), input, [&](fx::effect::PassMode, const auto& r) {
    const fx::test::Diff d = fx::test::compare(
        r.output, [&](int x, int y, int c) { return 0.5 * double(r.input.pixel(x, y)[c]); });
    CHECK(d.maxAbs == 0.0);
  });
}
