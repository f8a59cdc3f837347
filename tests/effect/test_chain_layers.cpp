// Textures of layers in chains (docs/effect-format.md, "textures of levels"): the fixture
// layer_stack's three same-size outputs become the layers of one texture, which the plan's text
// and JSON (as `fxgraph plan` prints them) list with its layers under it and count once, and
// which --no-levels leaves as three textures of the same bytes. The errors are in
// tests/effect/bad/layer_* (test_bad_files.cpp); the pixels in tests/gl/test_layer_views.cpp.
#include <doctest/doctest.h>

#include <cstdlib>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "tests/cli_runner.h"

using namespace fx;

namespace {

effect::ExpandedChain stackChain(bool layers, int instances = 1) {
  const std::string root = FXGRAPH_SOURCE_DIR;
  effect::ExpandOptions options;
  options.levels = layers;
  std::string text = R"({"effects": [{"effect": "layer_stack"})";
  for (int k = 1; k < instances; ++k) text += R"(, {"effect": "layer_stack"})";
  auto chain = effect::loadAndExpandChain(effect::ChainSource::text(text + "]}", "chain.json"),
                                          {root + "/tests/effect/fixtures/effects"}, options);
  REQUIRE_MESSAGE(chain.ok(), errorText(chain));
  return std::move(chain.value());
}

graph::Plan stackPlan(const effect::ExpandedChain& chain) {
  auto plan = graph::compile(chain.graph, graph::CompileOptions{64, 48});
  REQUIRE_MESSAGE(plan.ok(), errorText(plan));
  return std::move(plan.value());
}

bool stackHas(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("layers: the plan shows the layers under their texture and counts them once") {
  const graph::Plan plan = stackPlan(stackChain(true));
  const int tex = plan.findResource("layer_stack/stack");
  REQUIRE(tex >= 0);
  CHECK(plan.resources[size_t(tex)].layers == 3);
  CHECK(plan.resources[size_t(tex)].levels == 1);
  CHECK(plan.resources[size_t(tex)].childCount() == 3);
  for (int j = 0; j < 3; ++j) {
    const int leaf = plan.findResource("layer_stack/stack.layer[" + std::to_string(j) + "]");
    REQUIRE(leaf >= 0);
    CHECK(plan.resources[size_t(leaf)].parent == tex);
    CHECK(plan.resources[size_t(leaf)].layer == j);
  }
  REQUIRE(plan.physical.size() == 1);
  CHECK(plan.physical[0].layers == 3);
  CHECK(plan.physicalBytes == 3 * 64 * 48 * 8);
  CHECK(plan.unaliasedBytes == plan.physicalBytes);  // the leaves add nothing

  const std::string text = graph::planToText(plan);
  CAPTURE(text);
  CHECK(stackHas(text,
                 "  layer_stack/stack             rgba16f  64x48  #0        0..3      3 layers\n"));
  CHECK(stackHas(text, "    layer_stack/stack.layer[2]           64x48            0..3\n"));
  CHECK(stackHas(text, "72.0 KiB  layer_stack/stack (3 layers)\n"));
  CHECK(stackHas(text, "memory: 72.0 KiB physical, 72.0 KiB unaliased"));

  const json::Value j = graph::planToJson(plan);
  const json::Value* stack = nullptr;
  for (const json::Value& r : j["resources"]) {
    CHECK_FALSE(r["name"] == "layer_stack/stack.layer[0]");  // leaves only under their texture
    if (r["name"] == "layer_stack/stack") stack = &r;
  }
  REQUIRE(stack != nullptr);
  CHECK((*stack)["layers"] == 3);
  REQUIRE((*stack)["subresources"].size() == 3);
  CHECK((*stack)["subresources"][1]["name"] == "layer_stack/stack.layer[1]");
  CHECK((*stack)["subresources"][1]["layer"] == 1);
  CHECK((*stack)["subresources"][1]["width"] == 64);
  CHECK(j["physical"][0]["layers"] == 3);
}

TEST_CASE("layers: --no-levels makes each layer a texture of its own, with the same bytes") {
  const graph::Plan layered = stackPlan(stackChain(true));
  const graph::Plan separate = stackPlan(stackChain(false));
  CHECK(separate.findResource("layer_stack/stack") < 0);
  CHECK(separate.findResource("layer_stack/f[2]") >= 0);
  CHECK(separate.physical.size() == 3);
  CHECK(separate.physicalBytes == layered.physicalBytes);
  CHECK(separate.unaliasedBytes == layered.unaliasedBytes);
}

TEST_CASE("layers: two instances get a texture of layers each") {
  const graph::Plan plan = stackPlan(stackChain(true, 2));
  const int first = plan.findResource("layer_stack/stack");
  const int second = plan.findResource("layer_stack#2/stack");
  REQUIRE(first >= 0);
  REQUIRE(second >= 0);
  CHECK(plan.resources[size_t(second)].layers == 3);
  CHECK(plan.findResource("layer_stack#2/stack.layer[2]") >= 0);
}

#ifdef FXGRAPH_CLI
TEST_CASE("layers: fxgraph plan prints the layers under their texture, and --no-levels three") {
  const std::string fixtures = std::string(FXGRAPH_SOURCE_DIR) + "/tests/effect/fixtures/effects";
  const std::string chain = fx::test::writeScratch("layers/stack.chain.json",
                                                   R"({"effects": [{"effect": "layer_stack"}]})");
  // The child fxgraph finds the fixture through the search path it inherits (library.h).
  REQUIRE(setenv("FXGRAPH_EFFECT_PATH", fixtures.c_str(), 1) == 0);
  const fx::test::CliRun text = fx::test::fxgraph("plan --size 64x48 '" + chain + "'");
  const fx::test::CliRun json = fx::test::fxgraph("plan --size 64x48 --json '" + chain + "'");
  const fx::test::CliRun separate =
      fx::test::fxgraph("plan --size 64x48 --no-levels '" + chain + "'");
  unsetenv("FXGRAPH_EFFECT_PATH");
  REQUIRE_MESSAGE(text.code == 0, text.err);
  CHECK(stackHas(text.out, "#0        0..3      3 layers\n"));
  CHECK(stackHas(text.out, "    layer_stack/stack.layer[0]           64x48            2..3\n"));
  CHECK(stackHas(text.out, "memory: 72.0 KiB physical, 72.0 KiB unaliased"));
  REQUIRE(json.code == 0);
  CHECK(stackHas(json.out, R"("name": "layer_stack/stack.layer[1]")"));
  CHECK(stackHas(json.out, R"("layers": 3)"));
  REQUIRE(separate.code == 0);
  CHECK_FALSE(stackHas(separate.out, "layer_stack/stack"));
  CHECK(stackHas(separate.out, "  layer_stack/f[2] "));
  CHECK(stackHas(separate.out, "3 physical textures"));
  CHECK(stackHas(separate.out, "memory: 72.0 KiB physical, 72.0 KiB unaliased"));
}
#endif
