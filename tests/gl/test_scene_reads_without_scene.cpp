// A chain that reads scene.depth, scene.velocity or scene.normal on an input image, without a
// scene to render them, is an error at the first entry that reads the buffer (like masks and
// areas without a scene), not a read of zeros: engine/gl/scene_reads.h, applied by ChainRenderer.
#include <doctest/doctest.h>

#include "engine/core/error_ids.h"
#include "engine/effect/chain_load.h"
#include "engine/gl/scene_reads.h"
#include "engine/graph/plan.h"
#include "tests/cli_runner.h"
#include "tests/error_id_lists.h"

namespace {

using fx::test::kRepo;

fx::Errors refusals(const std::string& text) {
  auto chain = fx::effect::loadAndExpandChain(fx::effect::ChainSource::text(text, "reads.json"),
                                              {kRepo + "/effects"});
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  auto plan = fx::graph::compile(chain->graph, {32, 16});
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  return fx::gl::sceneBuffersWithoutScene(plan.value());
}

}  // namespace

TEST_CASE("scene reads: depth and normals without a scene are an error at the first entry") {
  // Line 2, column 14: the second entry, the first to read scene.depth and scene.normal (edge's
  // geometry pass); the third reads them too and adds no error of its own.
  const fx::Errors e = refusals(R"({"effects": [{"effect": "negative"},
             {"effect": "edge", "params": {"geometry": 1}},
             {"effect": "edge", "name": "again", "params": {"geometry": 1}}]})");
  CHECK(fx::test::errorIds(e) ==
        std::vector<std::string>{"reads.json:2:14: exec_scene_buffer_needs_scene",
                                 "reads.json:2:14: exec_scene_buffer_needs_scene"});
  REQUIRE(e.size() == 2);
  CHECK(e[0].message ==
        "'edge' reads scene.depth, which only a scene renders: pass --scene or set \"scene\" in "
        "the chain");
  CHECK(e[1].message.find("scene.normal") != std::string::npos);
}

TEST_CASE("scene reads: entries that read no scene buffer, or only scene.color, are fine") {
  // edge at geometry 0 has no pass that reads the buffers.
  CHECK(refusals(R"({"effects": [{"effect": "edge"}, {"effect": "negative"}]})").empty());
  CHECK(refusals(R"({"effects": [{"effect": "underwater", "params": {"use_depth": 0}}]})").empty());
  CHECK(fx::test::errorIds(refusals(R"({"effects": [{"effect": "depth_fog"}]})")) ==
        std::vector<std::string>{"reads.json:1:14: exec_scene_buffer_needs_scene"});
}

#ifdef FXGRAPH_CLI
TEST_CASE("scene reads: fxgraph render on an input image refuses a chain that reads depth") {
  const std::string file = fx::test::writeScratch(
      "depth_on_image.json", R"({"input": ")" + kRepo + R"(/assets/images/input_small.png",
 "effects": [{"effect": "edge", "params": {"geometry": 1}}]})");
  const auto r = fx::test::runCli(FXGRAPH_CLI, "render '" + file + "'");
  CHECK(r.code == 1);
  CHECK(r.err == file +
                     ":2:14: error: 'edge' reads scene.depth, which only a scene renders: pass "
                     "--scene or set \"scene\" in the chain\n" +
                     file +
                     ":2:14: error: 'edge' reads scene.normal, which only a scene renders: pass "
                     "--scene or set \"scene\" in the chain\n" +
                     file + ": 2 errors, 0 warnings\n");
  // The same chain with the default scene renders.
  const auto ok =
      fx::test::runCli(FXGRAPH_CLI, "render '" + file + "' --scene '" + kRepo +
                                        "/assets/scenes/default.gltf' --size 64x36 "
                                        "--out '" +
                                        fx::test::scratchDir().string() + "/depth_scene.png'");
  CHECK_MESSAGE(ok.code == 0, ok.err);
}
#endif
