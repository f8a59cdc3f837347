// Textures of levels in chains (docs/effect-format.md, "textures of levels"): bloom's pyramids
// become two textures of levels with the same bytes as the separate textures of --no-levels,
// the plan golden tests/golden/chains/bloom_levels.plan.json (tools/update-goldens.sh writes it
// with `fxgraph plan --json`), and a texture that gets one level stays an ordinary one. The
// errors are in tests/effect/bad/level_* (test_bad_files.cpp); the pixels in
// tests/gl/test_level_views.cpp; `fxgraph plan` with and without --no-levels at the end.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_json.h"
#include "tests/cli_runner.h"
#include "tests/expanded_lookup.h"
#include "tests/test_files.h"

using namespace fx;

using fx::test::kRepo;

namespace {

effect::ExpandedChain expandFile(const std::string& path, bool levels) {
  effect::ExpandOptions options;
  options.levels = levels;
  auto chain = effect::loadAndExpandChain(path, {kRepo + "/effects"}, options);
  REQUIRE_MESSAGE(chain.ok(), errorText(chain));
  return std::move(chain.value());
}

effect::ExpandedChain expandTextWithLevels(const std::string& text, bool levels = true) {
  effect::ExpandOptions options;
  options.levels = levels;
  auto chain = effect::loadAndExpandChain(effect::ChainSource::text(text, "chain.json"),
                                          {kRepo + "/effects"}, options);
  REQUIRE_MESSAGE(chain.ok(), errorText(chain));
  return std::move(chain.value());
}

graph::Plan compiled(const effect::ExpandedChain& chain, int w = 1920, int h = 1080) {
  return fx::test::compiledPlan(chain, {w, h});
}

}  // namespace

TEST_CASE("levels: bloom's plan matches its golden, two textures of levels") {
  const std::string dir = kRepo + "/tests/golden/chains/";
  const graph::Plan plan = compiled(expandFile(dir + "bloom_levels.chain.json", true));
  CHECK(graph::planToJsonText(plan) == fx::test::readFile(dir + "bloom_levels.plan.json"));
  REQUIRE(plan.physical.size() == 2);
  CHECK(plan.physical[0].levels == 6);  // bright and 5 down steps
  CHECK(plan.physical[1].levels == 5);  // 5 up steps, the full-size one at level 0
  const int down = plan.findResource("bloom/down_levels");
  REQUIRE(down >= 0);
  CHECK(plan.resources[size_t(down)].childCount() == 6);
  CHECK(plan.findResource("bloom/down_levels.mip[5]") >= 0);
  CHECK(plan.findResource("bloom/bright") < 0);

  // --no-levels: the same chain as 11 textures, the same bytes; each level is counted once.
  const graph::Plan separate = compiled(expandFile(dir + "bloom_levels.chain.json", false));
  CHECK(separate.physical.size() == 11);
  CHECK(separate.findResource("bloom/bright") >= 0);
  CHECK(plan.physicalBytes == separate.physicalBytes);
  CHECK(plan.unaliasedBytes == separate.unaliasedBytes);
  CHECK(plan.physicalBytes == plan.unaliasedBytes);
}

TEST_CASE("levels: at odd sizes the levels are the sizes the separate textures had") {
  const std::string text = R"({"effects": [{"effect": "bloom", "params": {"levels": 8}}]})";
  for (const std::pair<int, int>& size : {std::pair{1, 1}, std::pair{333, 77}}) {
    CAPTURE(size.first);
    const graph::Plan a = compiled(expandTextWithLevels(text, false), size.first, size.second);
    const graph::Plan b = compiled(expandTextWithLevels(text), size.first, size.second);
    CHECK(a.unaliasedBytes == b.unaliasedBytes);
    if (size.first == 1) {
      // 1x1 has one level: each texture keeps it, and the other 8 levels of each are 1x1
      // resources of their own, which alias like the separate textures do.
      const int tex = b.findResource("bloom/down_levels");
      REQUIRE(tex >= 0);
      CHECK(b.resources[size_t(tex)].levels == 1);
      const int past = b.findResource("bloom/down_levels.mip[3]");
      REQUIRE(past >= 0);
      CHECK(b.resources[size_t(past)].parent < 0);
      CHECK(b.resources[size_t(past)].physical >= 0);
      CHECK(b.physical.size() == a.physical.size());
      CHECK(b.physicalBytes == a.physicalBytes);
    } else {
      CHECK(a.physical.size() == 17);
      CHECK(b.physical.size() == 2);  // 333 has 9 levels, as many as the down pyramid
      CHECK(a.unaliasedBytes == b.physicalBytes);
    }
    for (int k = 0; k < 8; ++k) {
      CAPTURE(k);
      const int sep = a.findResource("bloom/down[" + std::to_string(k) + "]");
      const int lev = b.findResource("bloom/down_levels.mip[" + std::to_string(k + 1) + "]");
      REQUIRE(sep >= 0);
      REQUIRE(lev >= 0);
      CHECK(a.resources[size_t(sep)].width == b.resources[size_t(lev)].width);
      CHECK(a.resources[size_t(sep)].height == b.resources[size_t(lev)].height);
    }
  }
}

TEST_CASE("levels: a texture that gets one level stays an ordinary texture") {
  // One bloom level: the down texture has bright and down[0], the up texture up[0] alone.
  const graph::Plan plan = compiled(
      expandTextWithLevels(R"({"effects": [{"effect": "bloom", "params": {"levels": 1}}]})"));
  CHECK(plan.findResource("bloom/down_levels.mip[1]") >= 0);
  CHECK(plan.findResource("bloom/up[0]") >= 0);
  CHECK(plan.findResource("bloom/up_levels") < 0);
  CHECK(plan.physical.size() == 2);
}

TEST_CASE("levels: two instances get a texture of levels each") {
  const graph::Plan plan = compiled(expandTextWithLevels(
      R"({"effects": [{"effect": "bloom"}, {"effect": "bloom", "params": {"levels": 3}}]})"));
  const int first = plan.findResource("bloom/down_levels");
  const int second = plan.findResource("bloom#2/down_levels");
  REQUIRE(first >= 0);
  REQUIRE(second >= 0);
  CHECK(plan.resources[size_t(first)].levels == 6);
  CHECK(plan.resources[size_t(second)].levels == 4);
  CHECK(plan.findResource("bloom#2/up_levels.mip[2]") >= 0);
}

#ifdef FXGRAPH_CLI
TEST_CASE("levels: fxgraph plan prints the mip levels under their texture, and --no-levels 11") {
  const std::string chain = kRepo + "/tests/golden/chains/bloom_levels.chain.json";
  const fx::test::CliRun levels = fx::test::fxgraph("plan --size 64x48 '" + chain + "'");
  const fx::test::CliRun separate =
      fx::test::fxgraph("plan --size 64x48 --no-levels '" + chain + "'");
  const auto has = [](const fx::test::CliRun& run, const std::string& part) {
    return run.out.find(part) != std::string::npos;
  };
  REQUIRE_MESSAGE(levels.code == 0, levels.err);
  CHECK(has(levels, "12 passes (0 culled), 4 resources, 2 physical textures"));
  CHECK(
      has(levels, "  bloom/down_levels           rgba16f  64x48  #0        0..10     6 levels\n"));
  CHECK(has(levels, "    bloom/down_levels.mip[5]           2x1              5..6\n"));
  CHECK(has(levels, "  #1  rgba16f  64x48  32.0 KiB  bloom/up_levels (5 levels)\n"));
  CHECK_FALSE(has(levels, "bloom/bright"));
  REQUIRE_MESSAGE(separate.code == 0, separate.err);
  CHECK(has(separate, "12 passes (0 culled), 13 resources, 11 physical textures"));
  CHECK(has(separate, "  bloom/down[4]  rgba16f  2x1    #5        5..6\n"));
  CHECK_FALSE(has(separate, "_levels"));
  // The same bytes either way; a texture of levels lives as long as its longest-lived level.
  const std::string memory = "memory: 64.0 KiB physical, 64.0 KiB unaliased (ratio 1.00); ";
  CHECK(has(levels, memory + "at most 64.0 KiB alive at once"));
  CHECK(has(separate, memory + "at most 54.0 KiB alive at once"));
}
#endif
