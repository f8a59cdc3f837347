// `filter: mipmap` on a pass output: the plan gives it a mip chain (its own descriptor class,
// every level's bytes), and the executor rebuilds the levels after each write, so a read at
// level 2 sees 4x4 means of what the pass wrote (tests/effects/mip_probe).
#include "engine/effect/chain_expand.h"
#include "engine/effect/library.h"
#include "tests/cli_runner.h"
#include "tests/effects/effect_harness.h"

TEST_CASE("pass mips: a pass output read with filter mipmap has levels that follow each write") {
  fx::test::glContext();
  const std::string chain = fx::test::writeScratch(
      "mip_chain.json",
      R"({"effect_path": [")" + fx::test::repoPath("tests/effects") +
          R"("], "output_format": "rgba32f", "effects": [{"effect": "mip_probe"}]})");
  auto expanded = fx::effect::loadAndExpandChain(chain, fx::effect::defaultEffectPath());
  REQUIRE_MESSAGE(expanded.ok(), fx::errorText(expanded));
  auto plan = fx::graph::compile(expanded->graph, {64, 32});
  REQUIRE(plan.ok());
  const fx::graph::PlanResource& copy =
      plan->resources.at(size_t(plan->findResource("mip_probe/copy")));
  CHECK(copy.mips);
  REQUIRE(copy.physical >= 0);
  const fx::graph::PhysicalTexture& tex = plan->physical.at(size_t(copy.physical));
  CHECK(tex.mips);
  // 64x32, 32x16, ..., 2x1, 1x1 of rgba32f.
  uint64_t bytes = 0;
  for (int w = 64, h = 32;; w = std::max(1, w / 2), h = std::max(1, h / 2)) {
    bytes += uint64_t(w) * h * 16;
    if (w == 1 && h == 1) break;
  }
  CHECK(tex.bytes == bytes);

  fx::gl::Executor ex;
  for (uint32_t seed : {1u, 2u}) {  // a second frame with new input: the levels follow
    const fx::Image input = fx::test::noiseImage(64, 32, seed);
    ex.setImportImage(fx::graph::kSceneColor, input, fx::graph::Format::rgba32f);
    if (seed == 1) REQUIRE(ex.prepare(plan.value(), expanded.value()).ok());
    ex.runFrame({});
    auto lod = ex.readImage("mip_probe/lod");
    REQUIRE(lod.ok());
    REQUIRE(lod->width == 16);
    REQUIRE(lod->height == 8);
    const fx::test::Diff d = fx::test::compare(lod.value(), [&](int x, int y, int c) {
      double sum = 0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) sum += input.pixel(4 * x + i, 4 * y + j)[c];
      return sum / 16;
    });
    MESSAGE("seed " << seed << ": max |level 2 - 4x4 mean| " << d.maxAbs);
    CHECK(d.maxAbs < 1e-5);  // box-filtered levels of fp32 values: rounding only
  }
}
