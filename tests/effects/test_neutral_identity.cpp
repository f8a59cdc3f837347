// Effects at their neutral settings return their input exactly in fp32 (docs/reliability.md,
// "Silently accepted"): no arithmetic that is an identity only in exact maths may run there.
#include <cmath>

#include "tests/effects/effect_harness.h"

namespace {

using fx::effect::PassMode;
using fx::test::RenderResult;

// Values where a rounding step shows: a small channel next to a large one (saturation's
// Y + (c - Y) * 1 turned (2^-10, 60000, 2^-10) into (0, 60000, 0)), negatives, tiny and fp16-range
// numbers, and alpha carried along.
fx::Image hardInput() {
  const float values[][4] = {{std::ldexp(1.0f, -10), 60000.0f, std::ldexp(1.0f, -10), 1.0f},
                             {-3.5f, 0.25f, 1e-30f, 0.5f},
                             {65504.0f, std::ldexp(1.0f, -24), 0.1f, 0.0f},
                             {0.18f, 0.18f, 0.18f, 1.0f}};
  fx::Image img = fx::test::flatImage(4, 3, 0.0f);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 4; ++c) img.pixel(x, y)[c] = values[(x + y) % 4][c];
  return img;
}

void checkIdentity(const std::string& chainText) {
  fx::effect::ExpandOptions options;
  options.fp32 = true;
  auto chain = fx::test::chainFromText(chainText, options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(chain.value(), hardInput(), [](PassMode, const RenderResult& r) {
    for (int y = 0; y < r.output.height; ++y)
      for (int x = 0; x < r.output.width; ++x)
        for (int c = 0; c < 4; ++c) {
          INFO("pixel " << x << "," << y << " channel " << c);
          CHECK(r.output.pixel(x, y)[c] == r.input.pixel(x, y)[c]);
        }
  });
}

}  // namespace

TEST_CASE("neutral identity: color_grade with every adjustment neutral and no LUT") {
  checkIdentity(R"({"effects": [{"effect": "color_grade", "params": {"lut_strength": 0}}],
                    "output_format": "rgba32f"})");
}
