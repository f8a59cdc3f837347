// The executor's promises that are not about pixels: steady frames allocate and compile
// nothing, re-preparing an unchanged plan reuses every object, timers come back without
// stalling, and a broken program leaves the running plan in place.
#include <glad/gl.h>

#include <string>

#include "engine/effect/chain_annotate.h"
#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"
#include "engine/effect/glsl_source.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"
#include "tests/expanded_lookup.h"
#include "tests/gl/gl_test_context.h"

namespace {

fx::effect::ExpandedChain expand(const std::string& text) {
  auto expanded = fx::effect::loadAndExpandChain(fx::effect::ChainSource::text(text, "chain.json"),
                                                 {std::string(FXGRAPH_SOURCE_DIR) + "/effects"});
  REQUIRE_MESSAGE(expanded.ok(), fx::errorText(expanded));
  return std::move(expanded.value());
}

fx::Image flat(int w, int h, float v) {
  fx::Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(size_t(w) * size_t(h) * 4, v);
  return img;
}

// Two passes of one source: "fuse": false keeps them apart (fused they would be one pass).
const char* kTwoNegatives = R"({"fuse": false, "effects": [{"effect": "negative"},
  {"effect": "negative", "params": {"amount": 0.5}}]})";

// kTwoNegatives compiled at w x h, and an executor (not prepared yet) whose scene.color is
// flat(w, h, value) in rgba16f.
struct TwoNegatives {
  TwoNegatives(int w, int h, float value, fx::effect::PassMode mode = fx::effect::PassMode::auto_)
      : chain(fx::effect::withMode(expand(kTwoNegatives), mode)),
        plan(fx::test::compiledPlan(chain, {w, h})) {
    ex.setImportImage(fx::graph::kSceneColor, flat(w, h, value), fx::graph::Format::rgba16f);
  }
  fx::gl::HeadlessContext& context = fx::test::glContext();  // first: the executor needs it
  fx::effect::ExpandedChain chain;
  fx::graph::Plan plan;
  fx::gl::Executor ex;
};

}  // namespace

TEST_CASE("steady frames and an unchanged re-prepare allocate and compile nothing") {
  TwoNegatives t(32, 16, 0.25f);
  fx::gl::Executor& ex = t.ex;
  REQUIRE(ex.prepare(t.plan, t.chain).ok());
  ex.runFrame({});
  const fx::gl::ExecutorStats first = ex.stats();
  // One source, but the second instance writes the rgba8 output: its imageStore format differs.
  CHECK(first.programCompiles == 2);
  for (int f = 0; f < 5; ++f) ex.runFrame({});
  const fx::gl::ExecutorStats steady = ex.stats();
  CHECK(steady.textureAllocations == first.textureAllocations);
  CHECK(steady.programCompiles == first.programCompiles);
  CHECK(steady.textures == first.textures);

  REQUIRE(ex.prepare(t.plan, t.chain).ok());
  ex.runFrame({});
  const fx::gl::ExecutorStats again = ex.stats();
  CHECK(again.textureAllocations == first.textureAllocations);
  CHECK(again.programCompiles == first.programCompiles);
  CHECK(again.framebuffers == first.framebuffers);
  CHECK(ex.frame() == 7);

  auto out = ex.readImage(fx::graph::kOutput);
  REQUIRE(out.ok());
  // 0.25 -> 0.75 -> mix(0.75, 0.25, 0.5) = 0.5, stored in rgba8: 128/255.
  CHECK(out->pixel(3, 3)[0] == doctest::Approx(128.0 / 255.0).epsilon(1e-6));
}

TEST_CASE("timer queries come back through the ring without stalling") {
  // llvmpipe's timers see fragment work.
  TwoNegatives t(64, 64, 0.5f, fx::effect::PassMode::fragment);
  fx::gl::Executor& ex = t.ex;
  REQUIRE(ex.prepare(t.plan, t.chain).ok());
  for (int f = 0; f < 2 * fx::gl::GpuTimers::kFramesInFlight; ++f) ex.runFrame({});
  ex.timers().collectAll();
  for (int p = 0; p < 2; ++p) {
    CHECK(ex.timers().samplesMs(p).size() == size_t(2 * fx::gl::GpuTimers::kFramesInFlight));
    CHECK(ex.timers().latestMs()[size_t(p)] >= 0.0);
  }
}

TEST_CASE("a GLSL error in a re-prepare keeps the previous plan running") {
  TwoNegatives t(8, 8, 0.25f);
  fx::gl::Executor& ex = t.ex;
  REQUIRE(ex.prepare(t.plan, t.chain).ok());

  fx::effect::ExpandedChain broken = t.chain;
  broken.programs[0].source.text =
      fx::effect::lineDirective(1, 1) + "vec4 effect(vec2 uv, ivec2 pixel) {\n  return nope;\n}\n";
  broken.programs[0].source.files = {"<prelude>", "effects/negative/negative.glsl"};
  const fx::Status st = ex.prepare(t.plan, broken);
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().str().find("effects/negative/negative.glsl:2:") == 0);

  ex.runFrame({});
  auto out = ex.readImage(fx::graph::kOutput);
  REQUIRE(out.ok());
  CHECK(out->pixel(0, 0)[0] == doctest::Approx(128.0 / 255.0).epsilon(1e-6));
}

TEST_CASE("preparing for validate compiles every program and allocates no texture") {
  // `fxgraph validate` only needs the compile errors; it allocated the plan's textures too, so a
  // 130-byte effect with a 16384x16384 pass took 19.8 s and 2.1 GB to validate.
  (void)fx::test::glContext();  // the executor needs a context
  const fx::effect::ExpandedChain chain = expand(kTwoNegatives);
  const fx::graph::Plan plan = fx::test::compiledPlan(chain, {4096, 4096});
  fx::gl::Executor ex;
  fx::gl::ExecutorOptions options;
  options.timers = false;
  options.shadersOnly = true;
  REQUIRE(ex.prepare(plan, chain, options).ok());
  const fx::gl::ExecutorStats stats = ex.stats();
  CHECK(stats.programCompiles == 2);
  CHECK(stats.textureAllocations == 0);
  CHECK(stats.textures == 0);
}
