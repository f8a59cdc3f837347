// Subresources (docs/compiler.md, "Subresources"): mip levels and array layers of one texture
// read and written as resources of their own, allocated as one texture; the errors around them,
// each with its id and location, from C++ graphs and from graph files.
#include <doctest/doctest.h>

#include "engine/graph/graph_file.h"
#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "engine/graph/subresource.h"
#include "tests/error_id_lists.h"
#include "tests/graph/graph_builder.h"

using fx::test::errorIds;
using namespace fx::graph;
using namespace fx::graph::test;
using Lines = std::vector<std::string>;

namespace {

// A 4-level pyramid written level by level from the one above, then read back up into `lit`.
GraphBuilder pyramid() {
  GraphBuilder b;
  b.res("pyr", Format::rgba16f, 0.5).levels(4).res("lit");
  b.pass("down0", {kSceneColor}, {"pyr.mip[0]"});
  b.pass("down1", {"pyr.mip[0]"}, {"pyr.mip[1]"});
  b.pass("down2", {"pyr.mip[1]"}, {"pyr.mip[2]"});
  b.pass("down3", {"pyr.mip[2]"}, {"pyr.mip[3]"});
  b.pass("combine", {kSceneColor, "pyr"}, {"lit"});  // samples the whole pyramid
  b.pass("tonemap", {"lit"}, {kOutput});
  b.output(kOutput);
  return b;
}

}  // namespace

TEST_CASE("subresources: names split and join") {
  auto mip = parseSubresourceName("bloom/down.mip[12]");
  REQUIRE(mip);
  CHECK(mip->base == "bloom/down");
  CHECK(mip->layer == -1);
  CHECK(mip->mip == 12);
  auto both = parseSubresourceName("atlas.layer[3].mip[0]");
  REQUIRE(both);
  CHECK(both->base == "atlas");
  CHECK(both->layer == 3);
  CHECK(both->mip == 0);
  for (const char* name : {"plain", "x.mip[]", "x.mip[01]", ".mip[1]", "x.mip[-1]", "x.mips[1]",
                           "x.mip[1", "xmip[1]", "x.mip[a]"})
    CHECK_MESSAGE(!parseSubresourceName(name), name);
  CHECK(subresourceName("p", 4, 1, 0, 2) == "p.mip[2]");
  CHECK(subresourceName("p", 1, 3, 2, 0) == "p.layer[2]");
  CHECK(subresourceName("p", 2, 3, 1, 1) == "p.layer[1].mip[1]");
  CHECK(fullMipLevels(960, 540) == 10);
  CHECK(fullMipLevels(1, 1) == 1);
  CHECK(fullMipLevels(4097, 3) == 13);
}

TEST_CASE("subresources: levels are ordered, sized and allocated as one texture") {
  auto r = pyramid().compile(1920, 1080);
  REQUIRE(r.ok());
  const Plan& plan = r.value();
  CHECK(passOrder(plan) == Lines{"down0", "down1", "down2", "down3", "combine", "tonemap"});
  const PlanResource& pyr = resource(plan, "pyr");
  CHECK(pyr.levels == 4);
  CHECK(pyr.childCount() == 4);
  // Level sizes follow the floor / at-least-1 rule: 960x540, 480x270, 240x135, 120x67.
  const int widths[] = {960, 480, 240, 120}, heights[] = {540, 270, 135, 67};
  for (int k = 0; k < 4; ++k) {
    const PlanResource& level = resource(plan, "pyr.mip[" + std::to_string(k) + "]");
    CAPTURE(k);
    CHECK(level.parent == plan.findResource("pyr"));
    CHECK(level.mip == k);
    CHECK(level.width == widths[k]);
    CHECK(level.height == heights[k]);
    CHECK(level.physical == pyr.physical);
    CHECK(level.first == k);
    CHECK(level.last == 4);  // `combine` reads the texture whole, so every level
  }
  CHECK(pyr.first == 0);
  CHECK(pyr.last == 4);
  // One texture of 4 levels, each level counted once.
  REQUIRE(plan.physical.size() == 2);
  const PhysicalTexture& tex = plan.physical[size_t(pyr.physical)];
  CHECK(tex.levels == 4);
  CHECK(tex.resources == std::vector<int>{plan.findResource("pyr")});
  const uint64_t levelBytes = (960 * 540 + 480 * 270 + 240 * 135 + 120 * 67) * 8ull;
  CHECK(tex.bytes == levelBytes);
  CHECK(plan.unaliasedBytes == levelBytes + 1920 * 1080 * 8ull);
  CHECK(plan.physicalBytes == plan.unaliasedBytes);
  // The plan lists the pass as written: `pyr` whole.
  CHECK(passNamed(plan, "combine").reads ==
        std::vector<int>{plan.findResource(kSceneColor), plan.findResource("pyr")});
}

TEST_CASE("subresources: a level nothing reads is culled with its writer; the texture lives on") {
  GraphBuilder b;
  b.res("pyr", Format::rgba16f, 0.5).levels(3);
  b.pass("down0", {kSceneColor}, {"pyr.mip[0]"});
  b.pass("down1", {"pyr.mip[0]"}, {"pyr.mip[1]"});
  b.pass("down2", {"pyr.mip[1]"}, {"pyr.mip[2]"});
  b.pass("final", {"pyr.mip[1]"}, {kOutput});
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  const Plan& plan = r.value();
  CHECK(passNamed(plan, "down2").culled);
  CHECK_FALSE(passNamed(plan, "down1").culled);
  CHECK(resource(plan, "pyr.mip[2]").culled);
  CHECK(resource(plan, "pyr.mip[2]").physical == -1);
  CHECK_FALSE(resource(plan, "pyr").culled);
  CHECK(resource(plan, "pyr").last == plan.findPass("final"));
  // The texture keeps all 3 levels: a culled level is still part of its storage.
  CHECK(plan.physical[0].levels == 3);
}

TEST_CASE("subresources: a level modified in place gets versions; layers are separate resources") {
  GraphBuilder b;
  b.absolute("shadow", Format::depth32f, 1024, 1024).layers(3).res("lit");
  b.pass("c0", {kSceneDepth}, {"shadow.layer[0]"});
  b.pass("c1", {kSceneDepth}, {"shadow.layer[1]"});
  b.pass("c2", {kSceneDepth}, {"shadow.layer[2]"});
  b.pass("stamp", {}, {}).modifies({"shadow.layer[1]"});
  b.pass("light", {kSceneColor, "shadow"}, {"lit"});
  b.pass("tonemap", {"lit"}, {kOutput});
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  const Plan& plan = r.value();
  CHECK(passOrder(plan) == Lines{"c0", "c1", "c2", "stamp", "light", "tonemap"});
  const PlanResource& layer1 = resource(plan, "shadow.layer[1]");
  REQUIRE(layer1.versions.size() == 2);
  CHECK(layer1.versions[1].writer == plan.findPass("stamp"));
  CHECK(layer1.versions[1].readers == std::vector<int>{plan.findPass("light")});
  CHECK(resource(plan, "shadow.layer[2]").layer == 2);
  CHECK(plan.physical[size_t(resource(plan, "shadow").physical)].bytes == 3ull * 1024 * 1024 * 4);
}

TEST_CASE("subresources: textures of one class, size and level count alias; others do not") {
  GraphBuilder b;
  b.res("a", Format::rgba16f, 0.5).levels(3).res("b", Format::rgba16f, 0.5).levels(3);
  b.res("c", Format::rgba16f, 0.5).levels(2).res("m1").res("m2");
  b.pass("wa", {kSceneColor}, {"a.mip[0]", "a.mip[1]", "a.mip[2]"});
  b.pass("ra", {"a"}, {"m1"});
  b.pass("wb", {"m1"}, {"b.mip[0]", "b.mip[1]", "b.mip[2]"});
  b.pass("wc", {"b"}, {"c.mip[0]", "c.mip[1]"});
  b.pass("rc", {"c"}, {kOutput});
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  const Plan& plan = r.value();
  CHECK(resource(plan, "b").physical == resource(plan, "a").physical);  // disjoint: a 0..1, b 2..3
  CHECK(resource(plan, "c").physical != resource(plan, "a").physical);  // 2 levels, not 3
  CHECK(plan.physicalBytes < plan.unaliasedBytes);
}

TEST_CASE("subresources: plan text, JSON and DOT show levels under their texture") {
  auto r = pyramid().compile(1920, 1080);
  REQUIRE(r.ok());
  const std::string text = planToText(r.value());
  CHECK(hasText(text, "  pyr           rgba16f  960x540    #0        0..4      4 levels\n"));
  CHECK(hasText(text, "    pyr.mip[3]           120x67"));
  CHECK(hasText(text, "pyr (4 levels)"));
  const auto json = planToJson(r.value());
  bool leafAtTop = false;
  for (const auto& res : json["resources"]) leafAtTop |= res["name"] == "pyr.mip[0]";
  CHECK_FALSE(leafAtTop);
  const auto& pyr = json["resources"][0];
  CHECK(pyr["name"] == "pyr");
  CHECK(pyr["levels"] == 4);
  REQUIRE(pyr["subresources"].size() == 4);
  CHECK(pyr["subresources"][2]["name"] == "pyr.mip[2]");
  CHECK(pyr["subresources"][2]["mip"] == 2);
  CHECK(pyr["subresources"][2]["width"] == 240);
  CHECK(json["physical"][0]["levels"] == 4);
  const std::string dot = planToDot(r.value());
  CHECK(hasText(dot, "subgraph cluster_r0 {"));
  CHECK(hasText(dot, "label=\"pyr: 4 subresources\""));
}

TEST_CASE("subresources: each error has its id and the location of the pass or resource") {
  GraphBuilder b;
  b.res("plain").res("pyr", Format::rgba16f, 0.5).levels(3);
  b.res("arr").layers(2);
  b.history("h").levels(2);
  b.res("big", Format::rgba16f, 0.5).levels(12);  // 960x540 has 10
  b.pass("p0", {kSceneColor}, {"plain", "pyr.mip[0]", "arr.layer[0]", "big.mip[0]"});
  b.pass("none", {"plain.mip[1]"}, {"pyr.mip[1]"});
  b.pass("index", {"pyr.mip[3]", "arr.layer[2]"}, {"pyr.mip[2]"});
  b.pass("whole", {"plain"}, {"arr"});
  b.pass("taa", {"h", "big.mip[0]"}, {"h"});
  b.pass("final", {"pyr", "arr", "h"}, {kOutput});
  b.output(kOutput);
  auto r = b.compile(1920, 1080);
  REQUIRE_FALSE(r.ok());
  CHECK(errorIds(r) ==
        Lines{b.at("h") + "graph_subresource_kind", b.at("big") + "graph_subresource_count",
              b.at("none") + "graph_subresource_none", b.at("index") + "graph_subresource_index",
              b.at("index") + "graph_subresource_index",
              b.at("whole") + "graph_subresource_mixed"});
  const Lines messages = errorStrings(r);
  CHECK(
      hasText(messages[2], "pass 'none' reads 'plain.mip[1]', but 'plain' declares no mip levels"));
  CHECK(hasText(messages[3], "'pyr' has 3 mip levels (0 to 2), not 3"));
  CHECK(hasText(messages[5], "texture 'arr' is written whole by 'whole' and in part by 'p0'"));
  CHECK(hasText(messages[5], "\"modifies\""));
}

TEST_CASE("subresources: a texture written whole, then a level modified, is ordered") {
  GraphBuilder b;
  b.res("pyr", Format::rgba16f, 0.5).levels(3);
  b.pass("generate", {kSceneColor}, {"pyr"});
  b.pass("patch", {}, {}).modifies({"pyr.mip[1]"});
  b.pass("final", {"pyr"}, {kOutput});
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passOrder(r.value()) == Lines{"generate", "patch", "final"});
  CHECK_FALSE(passNamed(r.value(), "patch").culled);
  CHECK(resource(r.value(), "pyr.mip[1]").versions.size() == 2);
}

TEST_CASE("subresources: graph files report leaf names at the name") {
  const std::string text = R"({
  "resources": {
    "pyr": {"format": "rgba16f", "levels": 2},
    "flat": {"format": "rgba8"}
  },
  "passes": [
    {"name": "a", "reads": ["scene.color"], "writes": ["pyr.mip[0]", "pyr.mip[1]"]},
    {"name": "b", "reads": ["pyr.mip[2]", "flat.layer[0]"], "writes": ["output"]}
  ],
  "outputs": ["output"]
})";
  auto g = parseGraph(text, "f.graph.json");
  REQUIRE_FALSE(g.ok());
  CHECK(errorIds(g) == Lines{"f.graph.json:8:29: graph_subresource_index",
                             "f.graph.json:8:43: graph_subresource_none"});
  auto bad = parseGraph(R"({"resources": {"p": {"format": "r8", "levels": 16, "layers": 0}},
  "passes": [], "outputs": []})",
                        "g.graph.json");
  CHECK(errorIds(bad) ==
        Lines{"g.graph.json:1:48: json_out_of_range", "g.graph.json:1:62: json_out_of_range"});
}
