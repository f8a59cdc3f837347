// edge against tests/reference/edge.h, on the GPU in compute and fragment modes: luma edges
// (Sobel, Scharr) and geometry edges from depth and normal buffers given as imports.
#include "tests/reference/edge.h"

#include "tests/effects/effect_harness.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::EdgeParams;
using fx::ref::ImageD;

std::string edgeChainJson(const EdgeParams& p) {
  return fx::test::oneEffectChain(
      "edge", std::string("\"operator\": \"") + (p.scharr ? "scharr" : "sobel") +
                  "\", \"luma\": " + (p.luma ? "true" : "false") +
                  ", \"threshold\": " + fx::test::paramText(p.threshold) +
                  ", \"softness\": " + fx::test::paramText(p.softness) + ", \"color\": [" +
                  fx::test::paramText(p.color[0]) + ", " + fx::test::paramText(p.color[1]) + ", " +
                  fx::test::paramText(p.color[2]) + "], \"image\": " +
                  fx::test::paramText(p.image) + ", \"geometry\": " + (p.geometry ? "1" : "0") +
                  ", \"depth_threshold\": " + fx::test::paramText(p.depthThreshold) +
                  ", \"crease_angle\": " + fx::test::paramText(p.creaseAngle));
}

// The fp32 error bound of the edge effect for output values <= m. Display luma goes through
// pow (GLSL 4.50 section 8.1: exp2(y log2 x), a few ulps; llvmpipe and NVIDIA are within 16 ulps
// = 2^-20 of values <= 1), so every luma tap is off by <= 2^-20; the normalised kernel's weights
// sum to 1 on each side, so the gradient is off by <= 2 * 2^-20 (and length() adds an ulp). The
// ramp divides by the softness s: e is off by <= 3 * 2^-20 / s, which moves the output by that
// times |colour - image| <= m. A factor 4 covers the mix's own roundings and fused arithmetic.
double edgeTol(double softness, double m) {
  return 4.0 * (3.0 * std::ldexp(1.0, -20) / softness * m + 4.0 * std::ldexp(1.0, -24) * m);
}

// Renders the chain with scene.color, and scene.depth and scene.normal when given, as imports;
// the executor's default camera planes (0.1, 100) are EdgeParams's.
fx::test::RenderResult renderWith(const fx::effect::ExpandedChain& expanded, const fx::Image& color,
                                  const fx::Image* depth, const fx::Image* normal, PassMode mode) {
  fx::test::SceneImports scene;
  scene.depth = depth, scene.normal = normal;
  return fx::test::renderWithScene(expanded, color, scene, mode);
}

void checkLuma(const fx::Image& input, const EdgeParams& p, const std::string& what) {
  auto chain = fx::test::chainFromText(edgeChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(
      chain.value(), input, [&](PassMode mode, const fx::test::RenderResult& r) {
        CHECK(r.passes.size() == 1);  // geometry = 0: its pass does not run
        const ImageD in = fx::ref::toDouble(r.input);
        const ImageD ref = fx::ref::edge(in, p);
        // The bound scales with what the line colour is mixed with: max(1, |input| * image).
        const std::string w = what + " " + fx::test::modeName(mode);
        auto tol = [&](int x, int y, int c, double) {
          return edgeTol(p.softness, std::max(1.0, std::abs(in.at(x, y, c)) * p.image));
        };
        CHECK_MESSAGE(fx::test::checkNearBy(r.output, ref, tol, w) == 0, w);
      });
}

// A scene of two planes: a near square (window depth 0.9) in front of a far wall (0.99) whose
// left and right halves turn by 90 degrees, with background (depth 1, normal w 0) on top.
struct Geometry {
  fx::Image depth, normal;
};

Geometry twoPlanes(int w, int h) {
  Geometry g;
  g.depth = fx::test::noiseImage(w, h, 1);
  g.normal = fx::test::noiseImage(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool background = y < h / 5;
      const bool square = x > w / 4 && x < w / 2 && y > h / 3 && y < 2 * h / 3;
      float* d = g.depth.pixel(x, y);
      d[0] = background ? 1.0f : square ? 0.9f : 0.99f;
      float* n = g.normal.pixel(x, y);
      const bool left = x < 3 * w / 4 || square;
      n[0] = left ? 0.0f : 1.0f;
      n[1] = 0.0f;
      n[2] = left ? 1.0f : 0.0f;
      n[3] = background ? 0.0f : 1.0f;
    }
  return g;
}

}  // namespace

TEST_CASE("edge: Sobel and Scharr luma edges match the reference in both modes (fp32)") {
  // HDR noise with negatives: gradients of every size and direction; soft ramps so that the
  // result is a continuous function of the luma and the bound above applies everywhere.
  const fx::Image input = fx::test::noiseImage(53, 41, 21, -0.5f, 4.0f);
  for (bool scharr : {false, true}) {
    EdgeParams p;
    p.scharr = scharr;
    p.threshold = 0.1;
    p.softness = 0.25;
    p.color = {0.25, 0.5, 1.0};
    p.image = 0.75;
    checkLuma(input, p, scharr ? "scharr" : "sobel");
  }
}

TEST_CASE("edge: a step of the threshold's height is an edge, a smaller one is not (hard lines)") {
  // Display luma 0.25 | 0.5 (the luminance values that encode to them) left and right: both
  // columns next to the step read a gradient of exactly 0.25 in both operators.
  auto lumFor = [](double p) {  // invert displayLuma
    const double v = p <= 0.04045 ? p / 12.92 : std::pow((p + 0.055) / 1.055, 2.4);
    return v / (1.0 - v);
  };
  fx::Image img = fx::test::noiseImage(16, 8, 1);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      const float l = float(lumFor(x < 8 ? 0.25 : 0.5));
      float* px = img.pixel(x, y);
      px[0] = px[1] = px[2] = l;
      px[3] = 1.0f;
    }
  for (bool scharr : {false, true})
    for (double threshold : {0.24, 0.26}) {
      EdgeParams p;
      p.scharr = scharr;
      p.threshold = threshold;
      p.softness = 0.0;
      p.color = {1.0, 0.0, 0.0};
      auto chain = fx::test::chainFromText(edgeChainJson(p), fx::test::fp32Options());
      REQUIRE(chain.ok());
      fx::test::renderEachMode(chain.value(), img, [&](PassMode, const fx::test::RenderResult& r) {
        for (int x = 0; x < 16; ++x) {
          const bool line = threshold < 0.25 && (x == 7 || x == 8);
          CAPTURE(x);
          CHECK(r.output.pixel(x, 4)[0] == (line ? 1.0f : img.pixel(x, 4)[0]));
          CHECK(r.output.pixel(x, 4)[1] == (line ? 0.0f : img.pixel(x, 4)[1]));
        }
      });
    }
}

TEST_CASE("edge: NaN, Inf, 1e6, negatives and alpha 0; 1x1 and odd sizes") {
  // Non-finite pixels pass through and count as their neighbour's centre, so they draw no ring;
  // 1e6 maps to display luma ~1 and draws an ordinary line; negative luminance counts as 0.
  const fx::Image hard = fx::test::withHardValues(fx::test::noiseImage(48, 40, 4, 0.0f, 1.0f));
  EdgeParams p;
  p.softness = 0.25;
  p.color = {0.0, 1.0, 0.0};
  checkLuma(hard, p, "hard values");
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {1, 9}, {17, 2}})
    checkLuma(fx::test::noiseImage(w, h, uint32_t(w * 7 + h), 0.0f, 2.0f), p,
              std::to_string(w) + "x" + std::to_string(h));
  // A flat image has no edges at any threshold above 0: the output is the input exactly.
  fx::Image flat = fx::test::noiseImage(9, 7, 1);
  for (float& v : flat.rgba) v = 0.3f;
  p.threshold = 1e-3;
  p.softness = 0.0;
  auto chain = fx::test::chainFromText(edgeChainJson(p), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::checkIdentity(chain.value(), flat);
}

TEST_CASE("edge: geometry edges from depth and normals match the reference in both modes") {
  const int w = 64, h = 48;
  const Geometry g = twoPlanes(w, h);
  fx::Image color = fx::test::noiseImage(w, h, 3);
  for (float& v : color.rgba) v = 0.5f;  // flat: no luma edges, only geometry
  EdgeParams p;
  p.geometry = true;
  p.color = {1.0, 0.0, 0.0};
  auto chain = fx::test::chainFromText(edgeChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  const ImageD depth = fx::ref::toDouble(g.depth), normal = fx::ref::toDouble(g.normal);
  fx::test::forEachMode([&](PassMode mode) {
    const fx::test::RenderResult r = renderWith(chain.value(), color, &g.depth, &g.normal, mode);
    CHECK(r.passes.size() == 2);
    const ImageD ref = fx::ref::edge(fx::ref::toDouble(r.input), p, &depth, &normal, true);
    // The geometry strength is stored as r16f: the reference truncates it the same way; what
    // remains is fp32 against double across an fp16 step, 2^-10, times |colour - image| <= 1.
    CHECK(fx::test::checkNear(r.output, ref, 2.0 * std::ldexp(1.0, -10), 0.0,
                              "geometry " + fx::test::modeName(mode)) == 0);
    // The picture: the square's outline on the square (x = w/4 + 1 is on it, x = w/4 is wall),
    // the wall's crease at x = 3w/4 on both sides, the wall's top against the background, and
    // nothing inside a plane.
    const int y = h / 2;
    CHECK(r.output.pixel(w / 4 + 1, y)[1] == 0.0f);
    CHECK(r.output.pixel(w / 4, y)[1] == 0.5f);
    CHECK(r.output.pixel(3 * w / 4 - 1, y)[1] == 0.0f);
    CHECK(r.output.pixel(3 * w / 4, y)[1] == 0.0f);
    CHECK(r.output.pixel(5, h / 5)[1] == 0.0f);
    CHECK(r.output.pixel(5, h / 5 + 3)[1] == 0.5f);
    CHECK(r.output.pixel(10, y)[1] == 0.5f);
  });
}

TEST_CASE("edge: without geometry the chain reads no scene buffer; with it, depth and normal") {
  EdgeParams p;
  auto luma = fx::test::chainFromText(edgeChainJson(p));
  REQUIRE(luma.ok());
  p.geometry = true;
  auto geom = fx::test::chainFromText(edgeChainJson(p));
  REQUIRE(geom.ok());
  auto reads = [](const fx::effect::ExpandedChain& c, const std::string& name) {
    for (const auto& pass : c.graph.passes)
      for (const std::string& r : pass.reads)
        if (r == name) return true;
    return false;
  };
  CHECK(!reads(luma.value(), fx::graph::kSceneDepth));
  CHECK(!reads(luma.value(), fx::graph::kSceneNormal));
  CHECK(reads(geom.value(), fx::graph::kSceneDepth));
  CHECK(reads(geom.value(), fx::graph::kSceneNormal));
}
