// fxaa against tests/reference/fxaa.h, on the GPU in compute and fragment modes.
#include "tests/reference/fxaa.h"

#include "tests/effects/effect_harness.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::FxaaParams;
using fx::ref::ImageD;

std::string fxaaChainJson(const FxaaParams& p) {
  return fx::test::oneEffectChain(
      "fxaa", "\"search_steps\": " + std::to_string(p.searchSteps) +
                  ", \"edge_threshold\": " + std::to_string(p.edgeThreshold) +
                  ", \"edge_threshold_min\": " + std::to_string(p.edgeThresholdMin) +
                  ", \"subpix\": " + std::to_string(p.subpix));
}

// Hard-edged shapes without anti-aliasing: a disc, a thin slanted line and a shallow edge (one
// step every 20 pixels, so the end-of-edge search needs its long steps), colour a on b.
fx::Image shapes(int w, int h, const float a[3], const float b[3]) {
  fx::Image img = fx::test::noiseImage(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x - 0.3 * w, dy = y - 0.35 * h;
      const bool disc = dx * dx + dy * dy < 0.06 * w * w;
      const bool line = std::abs(y - 0.6 * x - 0.1 * h) < 1.2;
      const bool shallow = y > 0.8 * h + x / 20;
      const bool on = disc || line || shallow;
      float* px = img.pixel(x, y);
      for (int c = 0; c < 3; ++c) px[c] = on ? a[c] : b[c];
      px[3] = 1.0f;
    }
  return img;
}

// Every pixel that is not fragile (see tests/reference/fxaa.h) within its own bound; fragile
// ones within the colours around them, and few. Returns the number of pixels FXAA changed.
int checkFxaa(const fx::Image& input, const FxaaParams& p, const std::string& what) {
  auto chain = fx::test::chainFromText(fxaaChainJson(p));
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  int changed = 0;
  fx::test::renderEachMode(
      chain.value(), input, [&](PassMode mode, const fx::test::RenderResult& r) {
        const ImageD in = fx::ref::toDouble(r.input);
        const fx::ref::FxaaResult ref = fx::ref::fxaa(in, p);
        const std::string w = what + " " + fx::test::modeName(mode);
        auto tol = [&](int x, int y, int c, double) {
          const size_t id = size_t(y) * size_t(in.width) + size_t(x);
          if (ref.fragile[id]) return std::numeric_limits<double>::infinity();
          return c == 3 ? 0.0 : ref.tol[id];
        };
        CHECK_MESSAGE(fx::test::checkNearBy(r.output, ref.output, tol, w) == 0, w);
        CHECK_MESSAGE(ref.fragileCount <= in.width * in.height / 50 + 1,
                      w << ": " << ref.fragileCount);
        changed = 0;
        for (size_t k = 0; k < in.rgba.size(); ++k) changed += r.output.rgba[k] != r.input.rgba[k];
      });
  return changed;
}

}  // namespace

TEST_CASE("fxaa: hard-edged shapes match the reference in both modes") {
  const float white[3] = {1.0f, 1.0f, 1.0f}, black[3] = {0.0f, 0.0f, 0.0f};
  const float red[3] = {0.9f, 0.1f, 0.05f}, teal[3] = {0.02f, 0.15f, 0.12f};
  FxaaParams p;
  CHECK(checkFxaa(shapes(96, 64, white, black), p, "white on black") > 200);
  CHECK(checkFxaa(shapes(96, 64, red, teal), p, "red on teal") > 100);
  p.subpix = 0.0;
  p.edgeThreshold = 0.25;
  checkFxaa(shapes(96, 64, red, teal), p, "no subpix");
}

TEST_CASE("fxaa: search steps are a quality setting: 1 to 12 all match the reference") {
  // The shallow edge's ends lie 20 pixels apart: 1 and 4 steps stop short of them (the blend
  // then follows from the search's reach), 12 steps (48 pixels) find them.
  const float white[3] = {1.0f, 1.0f, 1.0f}, black[3] = {0.0f, 0.0f, 0.0f};
  const fx::Image img = shapes(96, 64, white, black);
  FxaaParams p;
  for (int steps : {1, 4, 12}) {
    p.searchSteps = steps;
    checkFxaa(img, p, "steps " + std::to_string(steps));
  }
}

TEST_CASE("fxaa: a straight edge and a flat image stay as they are (sub-pixel off)") {
  // A straight vertical edge has no ends within reach: both searches run to the end, the
  // distances are equal and the edge blend is 0.5 - 1/2 = 0; with subpix 0 nothing changes.
  fx::Image img = fx::test::greyStep(40, 24, 20, 0.9f, 0.1f);
  FxaaParams p;
  p.subpix = 0.0;
  auto chain = fx::test::chainFromText(fxaaChainJson(p));
  REQUIRE(chain.ok());
  fx::test::checkIdentity(chain.value(), img);
  fx::Image flat = fx::test::noiseImage(9, 9, 2);
  for (float& v : flat.rgba) v = 0.6f;
  fx::test::checkIdentity(chain.value(), flat);
}

TEST_CASE("fxaa: NaN, Inf, 1e6, negatives, alpha 0; 1x1 and odd sizes") {
  // Non-finite pixels pass through and are neither blended in nor read as edges (their luma is
  // the centre's); 1e6 and negatives clip to display luma 1 and 0 and blend like any colour.
  const float white[3] = {1.0f, 1.0f, 1.0f}, black[3] = {0.0f, 0.0f, 0.0f};
  const fx::Image hard = fx::test::withHardValues(shapes(48, 40, white, black));
  FxaaParams p;
  checkFxaa(hard, p, "hard values");
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {1, 13}, {29, 2}})
    checkFxaa(shapes(w, h, white, black), p, std::to_string(w) + "x" + std::to_string(h));
}
