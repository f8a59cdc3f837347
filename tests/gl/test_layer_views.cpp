// Array layers on real GL (docs/compiler.md, "Subresources"): the fixture effect layer_stack
// (tests/effect/fixtures/effects/layer_stack) writes three pointwise functions of its input into
// the three layers of one texture its passes declare ("level": "stack.layer[N-1-i]") and adds
// them in a fourth pass. As one 2D-array texture, each layer bound as a view of itself alone, it
// renders exactly the bytes of the three separate textures of --no-levels, and each layer holds
// what the CPU computes, in compute and fragment mode, at an even and an odd size.
#include <glad/gl.h>

#include <string>
#include <utility>
#include <vector>

#include "engine/effect/chain_annotate.h"
#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gl/gl_test_frames.h"
#include "tests/gl/gl_test_image.h"

namespace {

constexpr int kStackLayers = 3;

// The layer_stack fixture in `mode`, its layers one texture or, with `layers` off, a texture
// each (--no-levels).
fx::effect::ExpandedChain layeredChain(fx::effect::PassMode mode, bool layers) {
  const std::string root = FXGRAPH_SOURCE_DIR;
  fx::effect::ExpandOptions options;
  options.levels = layers;
  auto expanded = fx::effect::loadAndExpandChain(
      fx::effect::ChainSource::text(R"({"effects": [{"effect": "layer_stack"}]})", "chain.json"),
      {root + "/tests/effect/fixtures/effects", root + "/effects"}, options);
  REQUIRE_MESSAGE(expanded.ok(), fx::errorText(expanded));
  return fx::effect::withMode(std::move(expanded.value()), mode);
}

fx::graph::Plan layeredPlan(const fx::effect::ExpandedChain& chain, int w, int h) {
  auto plan = fx::graph::compile(chain.graph, fx::graph::CompileOptions{w, h});
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  return std::move(plan.value());
}

// Multiples of 1/64 from 0 to 255/64, different in every channel: each function of f.glsl is
// then exact in rgba16f, so the CPU's values are the GPU's to the bit.
fx::Image layerInput(int w, int h) {
  return fx::test::generatedImage(w, h, [&](int x, int y, float* p) {
    for (int c = 0; c < 3; ++c) p[c] = float((3 * x + 5 * y + 17 * c) % 256) / 64.0f;
    p[3] = 1.0f;
  });
}

// What instance i of pass f computes from the input pixel `c` (f.glsl).
void layerFunction(int i, const float* c, float* out) {
  for (int k = 0; k < 4; ++k) {
    if (i == 0) out[k] = 2.0f * c[k];
    if (i == 1) out[k] = 1.0f - c[k];
  }
  if (i == 2) {
    for (int k = 0; k < 3; ++k) out[k] = c[2 - k] * 0.5f + 0.25f;
    out[3] = c[3];
  }
}

void renderLayered(fx::gl::Executor& ex, const fx::graph::Plan& plan,
                   const fx::effect::ExpandedChain& chain) {
  fx::test::runOnImage(ex, plan, chain, layerInput(plan.width, plan.height));
}

std::string layerName(int j) { return "layer_stack/stack.layer[" + std::to_string(j) + "]"; }

// The layered chain against --no-levels in `mode` at w x h: the plans, the output's bytes and
// each layer's.
void checkLayeredAgainstSeparate(fx::effect::PassMode mode, int w, int h) {
  CAPTURE(fx::graph::passModeName(mode));
  CAPTURE(w);
  const fx::effect::ExpandedChain separate = layeredChain(mode, false);
  const fx::effect::ExpandedChain layered = layeredChain(mode, true);
  const fx::graph::Plan a = layeredPlan(separate, w, h), b = layeredPlan(layered, w, h);
  CHECK(a.physical.size() == size_t(kStackLayers));  // alive together until combine
  REQUIRE(b.physical.size() == 1);
  CHECK(b.physical[0].layers == kStackLayers);
  CHECK(b.physical[0].levels == 1);
  CHECK(b.findResource("layer_stack/f[0]") < 0);
  CHECK(a.findResource("layer_stack/stack") < 0);
  // The same texels, each layer counted once: three w x h rgba16f images.
  CHECK(b.physicalBytes == uint64_t(kStackLayers) * uint64_t(w) * uint64_t(h) * 8);
  CHECK(b.physicalBytes == a.physicalBytes);

  fx::gl::Executor exA, exB;
  renderLayered(exA, a, separate);
  renderLayered(exB, b, layered);
  auto outA = exA.readImage(fx::graph::kOutput), outB = exB.readImage(fx::graph::kOutput);
  REQUIRE(outA.ok());
  REQUIRE(outB.ok());
  CHECK(outA->rgba == outB->rgba);

  // Layer j is instance N-1-j's output: the separate texture's bytes and the CPU's values.
  const fx::Image input = layerInput(w, h);
  for (int j = 0; j < kStackLayers; ++j) {
    CAPTURE(j);
    const int i = kStackLayers - 1 - j;
    auto sep = exA.readImage("layer_stack/f[" + std::to_string(i) + "]");
    auto lay = exB.readImage(layerName(j));
    REQUIRE(sep.ok());
    REQUIRE(lay.ok());
    CHECK(lay->width == w);
    CHECK(lay->height == h);
    CHECK(lay->rgba == sep->rgba);
    const fx::Image want = fx::test::generatedImage(
        w, h, [&](int x, int y, float* p) { layerFunction(i, input.pixel(x, y), p); });
    CHECK(lay->rgba == want.rgba);
  }
}

}  // namespace

TEST_CASE("layers: three layers of one texture render the bytes of three separate textures") {
  fx::test::glContext();
  using fx::effect::PassMode;
  // Each mode at an even and an odd size.
  for (PassMode mode : {PassMode::compute, PassMode::fragment}) {
    checkLayeredAgainstSeparate(mode, 64, 48);
    checkLayeredAgainstSeparate(mode, 70, 42);
  }
}

TEST_CASE("layers: the storage is a 2D array and each layer a one-layer view, made once") {
  fx::test::glContext();
  const fx::effect::ExpandedChain layered = layeredChain(fx::effect::PassMode::compute, true);
  const fx::graph::Plan plan = layeredPlan(layered, 70, 42);
  fx::gl::Executor ex;
  renderLayered(ex, plan, layered);
  const uint32_t storage = ex.texture("layer_stack/stack");
  REQUIRE(storage != 0);
  GLint target = 0, depth = 0;
  glGetTextureParameteriv(storage, GL_TEXTURE_TARGET, &target);
  glGetTextureLevelParameteriv(storage, 0, GL_TEXTURE_DEPTH, &depth);
  CHECK(target == GL_TEXTURE_2D_ARRAY);
  CHECK(depth == kStackLayers);
  std::vector<uint32_t> views;
  for (int j = 0; j < kStackLayers; ++j) {
    CAPTURE(j);
    const uint32_t view = ex.texture(layerName(j));
    views.push_back(view);
    REQUIRE(view != 0);
    CHECK(view != storage);
    GLint minLayer = -1, numLayers = -1, viewTarget = 0, width = 0;
    glGetTextureParameteriv(view, GL_TEXTURE_VIEW_MIN_LAYER, &minLayer);
    glGetTextureParameteriv(view, GL_TEXTURE_VIEW_NUM_LAYERS, &numLayers);
    glGetTextureParameteriv(view, GL_TEXTURE_TARGET, &viewTarget);
    glGetTextureLevelParameteriv(view, 0, GL_TEXTURE_WIDTH, &width);
    CHECK(minLayer == j);
    CHECK(numLayers == 1);
    CHECK(viewTarget == GL_TEXTURE_2D);
    CHECK(width == 70);
  }
  // One storage of 3 layers; preparing again makes no new views and allocates nothing.
  const fx::gl::ExecutorStats before = ex.stats();
  CHECK(before.textureAllocations == 1 + 1);  // the stack and `output`
  REQUIRE(ex.prepare(plan, layered).ok());
  ex.runFrame({});
  CHECK(ex.stats().textures == before.textures);
  CHECK(ex.stats().textureAllocations == before.textureAllocations);
  CHECK(ex.texture("layer_stack/stack") == storage);
  for (int j = 0; j < kStackLayers; ++j) CHECK(ex.texture(layerName(j)) == views[size_t(j)]);
}
