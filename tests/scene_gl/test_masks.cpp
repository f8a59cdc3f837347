// Stencil-masked chain entries on the default scene (docs/default-scene.md, "Openings and their
// masks"): a masked effect changes exactly the visible pixels of its opening and nothing else.
#include "tests/scene_gl/mask_test_util.h"

using namespace fx::test::masks;

TEST_CASE("scene_gl: a masked negative changes exactly the window opening") {
  auto masked = render("mask_negative", R"({"effect": "negative", "mask": "window"})");
  auto full = render("full_negative", R"({"effect": "negative"})");
  const std::vector<bool> ref = visibleMask(*masked, "window", -5.5f);
  const Counts c = compare(*masked, masked->color, full->out, ref);
  MESSAGE("window: " << c.changed << " changed, " << c.expected << " in the CPU reference, "
                     << c.mismatched << " differ");
  checkMasked(c, 3800);  // docs/default-scene.md: 3932 at 640x360
}

TEST_CASE("scene_gl: the part of the triangle opening hidden by the pillar stays unchanged") {
  auto masked = render("mask_triangle", R"({"effect": "negative", "mask": "triangle"})");
  auto full = render("full_negative", R"({"effect": "negative"})");
  size_t hidden = 0;
  const std::vector<bool> ref = visibleMask(*masked, "triangle", -11.0f, &hidden);
  const Counts c = compare(*masked, masked->color, full->out, ref);
  MESSAGE("triangle: " << c.changed << " changed, " << c.expected << " visible and " << hidden
                       << " hidden in the CPU reference, " << c.mismatched << " differ");
  // The hidden pixels are outside the reference, so `mismatched` counts any that changed.
  CHECK(hidden > 250);
  CHECK(c.expected > 1000);  // 1116 visible, 305 behind the pillar
  CHECK(c.expected < 1300);
  CHECK(c.mismatched <= kEdgeTolerance);
  CHECK(c.wrongInside == 0);
}

TEST_CASE("scene_gl: a masked blur equals the full-screen blur inside the mask") {
  auto masked = render("mask_blur",
                       R"({"effect": "gaussian_blur", "params": {"sigma": 3}, "mask": "window"})");
  auto full = render("full_blur", R"({"effect": "gaussian_blur", "params": {"sigma": 3}})");
  const std::vector<bool> ref = visibleMask(*masked, "window", -5.5f);
  const Counts c = compare(*masked, masked->color, full->out, ref);
  MESSAGE("blur: " << c.changed << " changed, " << c.mismatched << " differ from the reference");
  CHECK(c.mismatched <= kEdgeTolerance);
  CHECK(c.wrongInside == 0);
  // Inside and outside, every pixel is either the blur's or the scene's.
  size_t other = 0;
  for (size_t px = 0; px < ref.size(); ++px)
    other += !samePixel(masked->out, full->out, px) && !samePixel(masked->out, masked->color, px);
  CHECK(other == 0);
}
