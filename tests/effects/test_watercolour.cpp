// watercolour against tests/reference/watercolour.h, on the GPU in compute and fragment modes.
// Each stage is checked against the double reference of that stage applied to the GPU's own
// previous stage, read back after the frame: the abstraction against kuwahara's reference (the
// effect borrows its shaders), the wobble against wobble's, the output against pigment's, each
// within the bound its reference derives. So an error is found in the stage that makes it, and
// no stage's bound has to carry the ones before it.
#include "tests/reference/watercolour.h"

#include "tests/effects/effect_harness.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::ref::KuwaharaMethod;
using fx::ref::StageResult;
using fx::ref::WatercolourParams;

std::string watercolourChainJson(const WatercolourParams& p) {
  const fx::ref::KuwaharaParams& k = p.abstraction;
  return fx::test::oneEffectChain(
      "watercolour",
      std::string("\"method\": \"") + fx::ref::kuwaharaMethodName(k.method) + "\", \"radius\": " +
          std::to_string(k.radius) + ", \"sectors\": " + std::to_string(k.sectors) +
          ", \"sharpness\": " + fx::test::paramText(k.sharpness) + ", \"smoothing\": " +
          fx::test::paramText(k.smoothing) + ", \"wobble\": " + fx::test::paramText(p.wobble) +
          ", \"wobble_scale\": " + fx::test::paramText(p.wobbleScale) +
          ", \"edge_darkening\": " + fx::test::paramText(p.edgeDarkening) + ", \"granulation\": " +
          fx::test::paramText(p.granulation) + ", \"flow\": " + fx::test::paramText(p.flow) +
          ", \"flow_scale\": " + fx::test::paramText(p.flowScale) + ", \"paper\": " +
          fx::test::paramText(p.paper) + ", \"paper_scale\": " + fx::test::paramText(p.paperScale));
}

struct WatercolourStages {
  fx::Image input, abstraction, wobbled, output;
};

// One frame of the chain with its intermediate stages read back. The stages must still hold
// their values after the frame: no later resource may share their physical textures.
WatercolourStages renderStages(const fx::effect::ExpandedChain& expanded, const fx::Image& input,
                               PassMode mode) {
  fx::test::glContext();
  const fx::effect::ExpandedChain chain = fx::effect::withMode(expanded, mode);
  auto plan = fx::graph::compile(chain.graph, {input.width, input.height});
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  for (const char* name : {"watercolour/abstract", "watercolour/wobble"}) {
    const int id = plan->findResource(name);
    REQUIRE(id >= 0);
    const fx::graph::PlanResource& res = plan->resources[size_t(id)];
    for (const fx::graph::PlanResource& other : plan->resources)
      if (&other != &res && other.physical >= 0 && other.physical == res.physical)
        REQUIRE_MESSAGE(other.first < res.first, name << " shares with " << other.name);
  }
  fx::gl::Executor ex;
  ex.setImportImage(fx::graph::kSceneColor, input, fx::graph::Format::rgba32f);
  REQUIRE(ex.prepare(plan.value(), chain).ok());
  ex.runFrame({});
  WatercolourStages s;
  auto read = [&](const std::string& name, fx::Image* to) {
    auto img = ex.readImage(name);
    REQUIRE_MESSAGE(img.ok(), fx::errorText(img));
    *to = std::move(img.value());
  };
  read(fx::graph::kSceneColor, &s.input);
  read("watercolour/abstract", &s.abstraction);
  read("watercolour/wobble", &s.wobbled);
  read(fx::graph::kOutput, &s.output);
  return s;
}

int checkStage(const fx::Image& gpu, const StageResult& ref, const std::string& what,
               bool alpha = true) {
  const int w = gpu.width;
  return fx::test::checkNearBy(
      gpu, ref.output,
      [&](int x, int y, int c, double) {
        const size_t id = size_t(y) * size_t(w) + size_t(x);
        if (ref.fragile[id]) return std::numeric_limits<double>::infinity();
        return c == 3 && !alpha ? 0.0 : ref.tol[id];
      },
      what);
}

// Every stage in both modes. Fragile pixels: kuwahara's own (its test bounds their number),
// and the wobble's, which need a non-finite texel next to a texel line: at most a few.
void checkWatercolour(const fx::Image& input, const WatercolourParams& p, const std::string& what) {
  auto chain = fx::test::chainFromText(watercolourChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::forEachMode([&](PassMode mode) {
    const WatercolourStages s = renderStages(chain.value(), input, mode);
    const std::string w = what + " " + fx::test::modeName(mode);
    const ImageD in = fx::ref::toDouble(s.input);
    const fx::ref::KuwaharaResult k = fx::ref::kuwahara(in, p.abstraction);
    StageResult abstraction{k.output, k.fragile, k.tol, k.fragileCount};
    // kuwahara keeps the centre's alpha exactly.
    CHECK_MESSAGE(checkStage(s.abstraction, abstraction, w + " abstraction", false) == 0, w);
    const StageResult wob = fx::ref::wobble(fx::ref::toDouble(s.abstraction), p);
    CHECK_MESSAGE(checkStage(s.wobbled, wob, w + " wobble") == 0, w);
    CHECK(wob.fragileCount <= 4);
    // pigment's bound holds for alpha too; that it keeps alpha exactly is checked below.
    const StageResult pig = fx::ref::pigment(fx::ref::toDouble(s.wobbled), p);
    CHECK_MESSAGE(checkStage(s.output, pig, w + " pigment") == 0, w);
    int alphaMoved = 0;
    for (int y = 0; y < input.height; ++y)
      for (int x = 0; x < input.width; ++x) {
        const float a = s.output.pixel(x, y)[3], b = s.wobbled.pixel(x, y)[3];
        alphaMoved += !(a == b || (std::isnan(a) && std::isnan(b)));
      }
    CHECK_MESSAGE(alphaMoved == 0, w);
  });
}

// Flat patches with noise of +-noise (times scale) and edges between them.
fx::Image watercolourPatches(int w, int h, uint32_t seed, float noise, float scale = 1.0f) {
  fx::Image img = fx::test::noiseImage(w, h, seed, -noise, noise);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int patch = (x * 3 / w + (y + x / 3) * 2 / h) % 3;
      const float base[3][3] = {{0.8f, 0.3f, 0.1f}, {0.2f, 0.5f, 0.9f}, {0.6f, 0.6f, 0.55f}};
      float* px = img.pixel(x, y);
      for (int c = 0; c < 3; ++c) px[c] = scale * base[patch][c] + px[c];
      px[3] = 1.0f;
    }
  return img;
}

WatercolourParams small() {
  WatercolourParams p;
  p.abstraction.radius = 3;
  p.wobbleScale = 8.0;  // wobble at 40 x 32 pixels too
  p.flowScale = 16.0;
  return p;
}

}  // namespace

TEST_CASE("watercolour: every stage matches its reference in both modes, all three abstractions") {
  const fx::Image input = watercolourPatches(48, 40, 3, 0.1f);
  for (KuwaharaMethod m : fx::ref::kKuwaharaMethods) {
    WatercolourParams p = small();
    p.abstraction.method = m;
    checkWatercolour(input, p, fx::ref::kuwaharaMethodName(m));
  }
}

TEST_CASE("watercolour: edges darken, flat washes stay flat without noise, wobble 0 is exact") {
  // A flat region with every noise off and no wobble: no gradient, so exactly the input.
  fx::Image flat = fx::test::noiseImage(24, 20, 1);
  for (int k = 0; k < 24 * 20 * 4; ++k) flat.rgba[size_t(k)] = k % 4 == 3 ? 1.0f : 0.4f;
  WatercolourParams p = small();
  p.wobble = 0.0;
  p.granulation = p.flow = p.paper = 0.0;
  p.edgeDarkening = 2.0;
  auto chain = fx::test::chainFromText(watercolourChainJson(p), fx::test::fp32Options());
  REQUIRE(chain.ok());
  fx::test::checkIdentity(chain.value(), flat);
  // A step from 0.2 to 0.8 in every channel (Kuwahara keeps it): the two columns at it darken by
  // the density 1 + 2 * 0.6 = 2.2, clamped to 2: C (1 - (1 - C)) = C^2; a column away, nothing.
  fx::Image step = flat;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 24; ++x)
      for (int c = 0; c < 3; ++c) step.pixel(x, y)[c] = x < 12 ? 0.2f : 0.8f;
  fx::test::renderEachMode(chain.value(), step, [&](PassMode, const fx::test::RenderResult& r) {
    const int y = 10;
    CHECK(r.output.pixel(11, y)[0] == doctest::Approx(0.04).epsilon(1e-5));
    CHECK(r.output.pixel(12, y)[0] == doctest::Approx(0.64).epsilon(1e-5));
    CHECK(r.output.pixel(9, y)[0] == 0.2f);
    CHECK(r.output.pixel(14, y)[0] == 0.8f);
  });
  // With the noises on, a flat wash is no longer flat (granulation, flow and paper show).
  WatercolourParams noisy = p;
  noisy.granulation = 0.3;
  auto textured = fx::test::chainFromText(watercolourChainJson(noisy), fx::test::fp32Options());
  REQUIRE(textured.ok());
  fx::test::renderEachMode(textured.value(), flat, [&](PassMode, const fx::test::RenderResult& r) {
    float lo = 1, hi = 0;
    for (int k = 0; k < 24 * 20; ++k) {
      lo = std::min(lo, r.output.rgba[size_t(k) * 4]);
      hi = std::max(hi, r.output.rgba[size_t(k) * 4]);
    }
    CHECK(hi - lo > 0.05f);
  });
}

TEST_CASE("watercolour: bright flat regions, NaN, Inf, 1e6, negatives and alpha 0; small sizes") {
  // Bright flat patches with +-0.01 of noise: the variance trap of kuwahara's abstraction, and
  // values above 1 that the pigment leaves alone.
  WatercolourParams p = small();
  p.abstraction.method = KuwaharaMethod::generalised;
  checkWatercolour(watercolourPatches(40, 32, 7, 0.01f, 1000.0f), p, "bright +- 0.01");
  // Non-finite pixels pass through every stage and are left out of their neighbours'.
  for (KuwaharaMethod m : fx::ref::kKuwaharaMethods) {
    WatercolourParams h = small();
    h.abstraction.method = m;
    h.abstraction.radius = 2;
    checkWatercolour(fx::test::withHardValues(watercolourPatches(48, 40, 9, 0.1f)), h,
                     std::string("hard values ") + fx::ref::kuwaharaMethodName(m));
  }
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {1, 11}, {23, 2}})
    checkWatercolour(watercolourPatches(w, h, uint32_t(w + h), 0.2f), p,
                     std::to_string(w) + "x" + std::to_string(h));
}
