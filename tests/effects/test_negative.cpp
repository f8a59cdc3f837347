#include "tests/effects/effect_harness.h"

namespace {

using fx::effect::PassMode;
using fx::test::RenderResult;

double negativeRef(const fx::Image& in, int x, int y, int c, double amount) {
  const double v = in.pixel(x, y)[c];
  return c == 3 ? v : v + (1.0 - v - v) * amount;  // GLSL mix(a, b, t) = a + (b - a) t
}

}  // namespace

TEST_CASE("negative matches its reference in compute and fragment modes") {
  auto chain = fx::test::chainFromText(
      R"({"effects": [{"effect": "negative", "params": {"amount": 0.75}}], "output_format": "rgba32f"})");
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  const fx::Image input = fx::test::noiseImage(67, 33, 1, -2.0f, 3.0f);
  fx::test::renderEachMode(chain.value(), input, [](PassMode, const RenderResult& r) {
    CHECK(r.passes.size() == 1);
    const auto d = fx::test::compare(
        r.output, [&](int x, int y, int c) { return negativeRef(r.input, x, y, c, 0.75); });
    // fp32 target, one mix: a few ulps of the largest magnitude (3).
    CHECK_MESSAGE(d.maxAbs <= 1e-6, "max error " << d.maxAbs << " at " << d.x << "," << d.y);
  });
}
