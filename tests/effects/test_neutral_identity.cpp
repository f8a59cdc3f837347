// Effects at their neutral settings return their input exactly in fp32 (issue 16,
// docs/reliability.md "Neutral settings"): no arithmetic that is an identity only in exact maths
// may run there. One row per effect that has a neutral setting; fxaa, kuwahara, neon, posterize,
// tonemap and watercolour have none (each of their settings changes the image by design), and
// depth_of_field, motion_blur and motion_blur_feedback are identities only through their own
// scene data, so they are checked with a still, in-focus scene.
#include <cmath>
#include <cstdio>
#include <string>

#include "tests/effects/effect_harness.h"

namespace {

using fx::effect::PassMode;

// Values where a rounding step shows: a small channel next to a large one (saturation's
// Y + (c - Y) * 1 turned (2^-10, 60000, 2^-10) into (0, 60000, 0)), negatives, tiny and fp16-range
// numbers, and alpha carried along.
fx::Image hardInput() {
  const float values[][4] = {{std::ldexp(1.0f, -10), 60000.0f, std::ldexp(1.0f, -10), 1.0f},
                             {-3.5f, 0.25f, 1e-30f, 0.5f},
                             {65504.0f, std::ldexp(1.0f, -24), 0.1f, 0.0f},
                             {0.18f, 0.18f, 0.18f, 1.0f}};
  fx::Image img = fx::test::flatImage(5, 3, 0.0f);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 4; ++c) img.pixel(x, y)[c] = values[(x + y) % 4][c];
  return img;
}

// A float as C's %a prints it: every bit shows.
std::string hex(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%a", double(v));
  return text;
}

struct Neutral {
  const char* effect;
  const char* params;  // the JSON object of the neutral setting
};

// The neutral setting of each effect that has one: the amount, strength or size at which it
// leaves the image alone.
const Neutral kNeutral[] = {
    {"bloom", R"({"intensity": 0})"},
    {"box_blur", R"({"radius": 0})"},
    {"chromatic_aberration", R"({"amount": 0, "distortion": 0})"},
    {"color_grade", R"({"lut_strength": 0})"},
    {"depth_fog", R"({"density": 0})"},
    {"depth_of_field", R"({"mode": "manual", "max_radius": 0})"},
    {"edge", R"({"threshold": 1, "softness": 0, "image": 1})"},
    {"film_grain", R"({"amount": 0})"},
    {"frost", R"({"amount": 0, "blur": 0})"},
    {"gaussian_blur", R"({"sigma": 0})"},
    {"lens_stars", R"({"intensity": 0})"},
    {"motion_blur", R"({"shutter": 0})"},
    {"motion_blur_feedback", R"({"blend": 0})"},
    {"negative", R"({"amount": 0})"},
    {"pixelate", R"({"pixel_size": 1})"},
    {"sharpen", R"({"amount": 0})"},
    {"ssao", R"({"strength": 0})"},
    {"tint_gradient", R"({"amount": 0})"},
    {"underwater", R"({"wobble": 0, "blur": 0, "absorption": [0, 0, 0], "caustics": 0})"},
    {"vignette", R"({"strength": 0})"},
};

}  // namespace

TEST_CASE("neutral identity: every effect with a neutral setting returns its input exactly") {
  const fx::Image input = hardInput();
  // A still plane facing the camera at window depth 0.5: nothing moves, nothing is occluded.
  const fx::Image depth = fx::test::flatImage(input.width, input.height, 0.5f);
  const fx::Image velocity = fx::test::flatImage(input.width, input.height, 0.0f);
  const fx::Image normal = fx::test::flatImage(input.width, input.height, 0.0f, 0.0f, 1.0f, 1.0f);
  const fx::test::SceneImports scene{&depth, &velocity, &normal};
  fx::effect::ExpandOptions options;
  options.fp32 = true;
  for (const Neutral& n : kNeutral) {
    INFO("effect: " << std::string(n.effect) << " " << std::string(n.params));
    auto chain = fx::test::chainFromText(std::string(R"({"effects": [{"effect": ")") + n.effect +
                                             R"(", "params": )" + n.params +
                                             R"(}], "output_format": "rgba32f"})",
                                         options);
    REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
    fx::test::forEachMode([&](PassMode mode) {
      // Two frames, so that an effect with history runs on a previous frame too.
      const fx::test::RenderResult r =
          fx::test::renderWithScene(chain.value(), input, scene, mode, {}, 2);
      size_t differ = 0;
      for (int y = 0; y < r.output.height; ++y)
        for (int x = 0; x < r.output.width; ++x)
          for (int c = 0; c < 4; ++c)
            if (!(r.output.pixel(x, y)[c] == input.pixel(x, y)[c]) && differ++ < 3)
              MESSAGE("pixel ", x, ",", y, " channel ", c, ": ", hex(r.output.pixel(x, y)[c]),
                      " instead of ", hex(input.pixel(x, y)[c]));
      CHECK(differ == 0);
    });
  }
}
