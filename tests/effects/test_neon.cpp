// neon against tests/reference/neon.h, on the GPU in compute and fragment modes: fixed, turning
// and spread hues, the image's own hue with grey (undefined HSL hue) handled, geometry lines
// from depth and normal imports, and the hard values.
#include "tests/reference/neon.h"

#include "tests/effects/effect_harness.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::ref::NeonParams;

std::string neonChainJson(const NeonParams& p) {
  const fx::ref::EdgeParams& e = p.edge;
  return fx::test::oneEffectChain(
      "neon", std::string("\"operator\": \"") + (e.scharr ? "scharr" : "sobel") +
                  "\", \"luma\": " + (e.luma ? "true" : "false") +
                  ", \"threshold\": " + fx::test::paramText(e.threshold) +
                  ", \"softness\": " + fx::test::paramText(e.softness) +
                  ", \"geometry\": " + (e.geometry ? "1" : "0") + ", \"hue_source\": \"" +
                  (p.imageHue ? "image" : "hue") + "\", \"hue\": " + fx::test::paramText(p.hue) +
                  ", \"hue_speed\": " + fx::test::paramText(p.hueSpeed) +
                  ", \"hue_spread\": " + fx::test::paramText(p.hueSpread) +
                  ", \"grey_saturation\": " + fx::test::paramText(p.greySaturation) +
                  ", \"saturation\": " + fx::test::paramText(p.saturation) +
                  ", \"lightness\": " + fx::test::paramText(p.lightness) + ", \"intensity\": " +
                  fx::test::paramText(p.intensity) + ", \"glow\": " + fx::test::paramText(p.glow) +
                  ", \"glow_radius\": " + fx::test::paramText(p.glowRadius) +
                  ", \"background\": " + fx::test::paramText(p.background));
}

// The fp32 bound of neon at a pixel whose input magnitude is m (u = 2^-24):
// - edge strength e: edge's own bound for a line colour of 1 (test_edge.cpp derives it),
//   de = 4 (3 2^-20 / s + 4 u);
// - line colour: the hue is a sum of terms up to H = |hue| + |speed| t + |spread| in degrees,
//   off by a few ulps, 8 u H; HSL channels move by at most 1/60 per degree, and round by a few
//   u: dc = 8 u H / 60 + 8 u. The image's hue adds 16 u / grey_saturation: its hue error grows
//   like 4 u / d near grey (d = max - min of the normalised colour) while its weight shrinks like
//   d / grey_saturation, and the weight's own error is 4 u / grey_saturation;
// - lines L = e I colour: dL = I (de + dc + 4 u);
// - glow G: the weights sum to 1, so dG = dL + 2 (2r + 2) u I over the two passes of radius r;
// - result b x + L + g G: dL + g dG + 3 u (b m + I + g I).
// A factor 2 covers fused multiply-adds and the order of the sums.
double neonTol(const NeonParams& p, double m) {
  const double u = std::ldexp(1.0, -24);
  const double de = 4.0 * (3.0 * std::ldexp(1.0, -20) / p.edge.softness + 4.0 * u);
  const double hues = std::abs(p.hue) + std::abs(p.hueSpeed) * p.time + std::abs(p.hueSpread);
  double dc = 8.0 * u * hues / 60.0 + 8.0 * u;
  if (p.imageHue) dc += 16.0 * u / p.greySaturation;
  const double dl = p.intensity * (de + dc + 4.0 * u);
  const int r = int(fx::ref::gaussianWeights(p.glowRadius).size()) - 1;
  const double dg = dl + 2.0 * (2.0 * r + 2.0) * u * p.intensity;
  return 2.0 * (dl + p.glow * dg + 3.0 * u * (p.background * m + p.intensity * (1.0 + p.glow)));
}

// Renders `frames` frames (the last at time (frames - 1) / 60, which p.time must be) and checks
// the output against the reference everywhere, NaN and Inf exactly.
void checkNeon(const fx::Image& input, const NeonParams& p, const std::string& what,
               int frames = 1) {
  auto chain = fx::test::chainFromText(neonChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(chain.value(), input, {frames, fx::graph::Format::rgba32f},
                           [&](PassMode mode, const fx::test::RenderResult& r) {
                             CHECK(r.passes.size() == 5);  // geometry = 0: its pass does not run
                             const ImageD in = fx::ref::toDouble(r.input);
                             const ImageD ref = fx::ref::neon(in, p).output;
                             const std::string w = what + " " + fx::test::modeName(mode);
                             auto tol = [&](int x, int y, int c, double) {
                               return c == 3 ? 0.0 : neonTol(p, std::abs(in.at(x, y, c)));
                             };
                             CHECK_MESSAGE(fx::test::checkNearBy(r.output, ref, tol, w) == 0, w);
                           });
}

// Colour patches with noise, and exact greys: what lines are drawn between.
fx::Image neonPatches(int w, int h, uint32_t seed, float noise) {
  fx::Image img = fx::test::noiseImage(w, h, seed, -noise, noise);
  const float base[4][3] = {
      {0.8f, 0.2f, 0.1f}, {0.1f, 0.5f, 0.9f}, {0.3f, 0.3f, 0.3f}, {2.0f, 2.0f, 2.0f}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int patch = (x * 2 / w) + 2 * (y * 2 / h);
      float* px = img.pixel(x, y);
      const bool grey = patch >= 2;
      for (int c = 0; c < 3; ++c) px[c] = base[patch][c] + (grey ? px[0] : px[c]);
      px[3] = 1.0f;
    }
  return img;
}

NeonParams testParams() {
  NeonParams p;
  p.edge.threshold = 0.02;
  p.edge.softness = 0.2;
  p.glowRadius = 2.5;
  return p;
}

}  // namespace

TEST_CASE("neon: Sobel and Scharr lines of a spread hue match the reference in both modes") {
  // HDR noise with negatives: gradients of every size, lines of every strength and hue.
  const fx::Image input = fx::test::noiseImage(53, 41, 31, -0.5f, 4.0f);
  for (bool scharr : {false, true}) {
    NeonParams p = testParams();
    p.edge.scharr = scharr;
    p.hue = 330.0;  // the spread crosses 360
    p.hueSpread = 200.0;
    checkNeon(input, p, scharr ? "scharr" : "sobel");
  }
}

TEST_CASE("neon: the hue turns with fx_time") {
  const fx::Image input = neonPatches(40, 32, 3, 0.05f);
  NeonParams p = testParams();
  p.hueSpeed = 240.0;
  p.time = 30.0 / 60.0;  // the 31st frame: the hue has turned by 120 degrees
  checkNeon(input, p, "t 0.5", 31);
  // The test would pass for a hue that ignored the time only if the two references agreed; they
  // differ by far more than the bound where there are lines.
  NeonParams still = p;
  still.time = 0.0;
  const ImageD in = fx::ref::toDouble(input);
  const ImageD a = fx::ref::neon(in, p).output, b = fx::ref::neon(in, still).output;
  double most = 0;
  for (size_t k = 0; k < a.rgba.size(); ++k) most = std::max(most, std::abs(a.rgba[k] - b.rgba[k]));
  CHECK(most > 0.1);
}

TEST_CASE("neon: the image's hue, boosted; grey (undefined HSL hue) takes the hue parameter") {
  const fx::Image input = neonPatches(48, 40, 5, 0.05f);
  NeonParams p = testParams();
  p.imageHue = true;
  checkNeon(input, p, "image hue");
  // Near-grey: greys with 1e-4 of colour noise, where the HSL hue is rounding noise. The fade
  // keeps the colour continuous, so the bound above holds there too.
  fx::Image nearGrey = fx::test::noiseImage(40, 32, 9, -1e-4f, 1e-4f);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 40; ++x)
      for (int c = 0; c < 3; ++c) nearGrey.pixel(x, y)[c] += x < 20 ? 0.2f : 0.7f;
  checkNeon(nearGrey, p, "near grey");
  // Exact greys: a step from 0.2 to 0.6. The lines must have hue 120 (pure green, exactly 0 in
  // red and blue), not the hue 0 (red) that RGB to HSL reports for grey.
  fx::Image step = fx::test::greyStep(16, 8, 8, 0.2f, 0.6f);
  NeonParams g = p;
  g.hue = 120.0;
  g.hueSpread = 0.0;
  g.background = 0.0;
  g.glow = 0.0;
  auto chain = fx::test::chainFromText(neonChainJson(g), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::renderEachMode(chain.value(), step, [&](PassMode, const fx::test::RenderResult& r) {
    for (int x : {7, 8}) {
      CAPTURE(x);
      CHECK(r.output.pixel(x, 4)[1] > 1.0f);
      CHECK(r.output.pixel(x, 4)[0] == 0.0f);
      CHECK(r.output.pixel(x, 4)[2] == 0.0f);
    }
    CHECK(r.output.pixel(2, 4)[1] == 0.0f);  // no edge, no line, no image
  });
}

TEST_CASE("neon: NaN, Inf, 1e6, negatives and alpha 0; 1x1 and odd sizes; intensity 0") {
  // Non-finite pixels pass through, draw no line and glow nowhere; 1e6 draws an ordinary line.
  const fx::Image hard = fx::test::withHardValues(fx::test::noiseImage(48, 40, 4, 0.0f, 1.0f));
  NeonParams p = testParams();
  checkNeon(hard, p, "hard values");
  p.imageHue = true;
  checkNeon(hard, p, "hard values, image hue");
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {1, 9}, {17, 2}})
    checkNeon(fx::test::noiseImage(w, h, uint32_t(w * 7 + h), 0.0f, 2.0f), p,
              std::to_string(w) + "x" + std::to_string(h));
  // Intensity 0 over the whole image: exactly the input, NaN and Inf included.
  NeonParams off = testParams();
  off.intensity = 0.0;
  off.background = 1.0;
  auto chain = fx::test::chainFromText(neonChainJson(off), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::renderEachMode(chain.value(), hard, [&](PassMode, const fx::test::RenderResult& r) {
    CHECK(fx::test::checkNear(r.output, fx::ref::toDouble(r.input), 0.0, 0.0, "off") == 0);
  });
}

TEST_CASE("neon: geometry lines from depth and normal imports match the reference") {
  // A near square (window depth 0.9) on a far wall (0.99) over a flat colour: no luma edges,
  // only the square's silhouette.
  const int w = 48, h = 40;
  fx::Image color = fx::test::noiseImage(w, h, 3), depth = color, normal = color;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool square = x > w / 4 && x < w / 2 && y > h / 3 && y < 2 * h / 3;
      float* c = color.pixel(x, y);
      c[0] = c[1] = c[2] = 0.5f;
      c[3] = 1.0f;
      depth.pixel(x, y)[0] = square ? 0.9f : 0.99f;
      float* n = normal.pixel(x, y);
      n[0] = n[1] = 0.0f;
      n[2] = n[3] = 1.0f;
    }
  NeonParams p = testParams();
  p.edge.geometry = true;
  auto chain = fx::test::chainFromText(neonChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  const ImageD dd = fx::ref::toDouble(depth), nd = fx::ref::toDouble(normal);
  fx::test::forEachMode([&](PassMode mode) {
    fx::test::glContext();
    const fx::effect::ExpandedChain moded = fx::effect::withMode(chain.value(), mode);
    auto plan = fx::graph::compile(moded.graph, {w, h});
    REQUIRE(plan.ok());
    fx::gl::Executor ex;
    ex.setImportImage(fx::graph::kSceneColor, color, fx::graph::Format::rgba32f);
    ex.setImportImage(fx::graph::kSceneDepth, depth, fx::graph::Format::r32f);
    ex.setImportImage(fx::graph::kSceneNormal, normal, fx::graph::Format::rgba32f);
    REQUIRE(ex.prepare(plan.value(), moded).ok());
    ex.runFrame({});
    CHECK(ex.passes().size() == 6);
    auto out = ex.readImage(fx::graph::kOutput);
    REQUIRE(out.ok());
    // fp32Options promotes edge's r16f geometry strength to r32f: the reference reads it
    // unrounded.
    const ImageD ref = fx::ref::neon(fx::ref::toDouble(color), p, &dd, &nd).output;
    auto tol = [&](int, int, int c, double) { return c == 3 ? 0.0 : neonTol(p, 0.5); };
    const std::string what = "geometry " + fx::test::modeName(mode);
    CHECK_MESSAGE(fx::test::checkNearBy(out.value(), ref, tol, what) == 0, what);
    // The silhouette is there: the square's outline glows brighter than the flat wall.
    CHECK(out.value().pixel(w / 4 + 1, h / 2)[2] > 1.0f);
    CHECK(out.value().pixel(3, 3)[2] < 0.2f);
  });
}
