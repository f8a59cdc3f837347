// Versions (docs/compiler.md, "Versions"): read-modify-write through `modifies`, imports'
// incoming contents, the errors around them, and how plans show them.
#include <doctest/doctest.h>

#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "tests/error_id_lists.h"
#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using namespace fx::graph::test;
using Lines = std::vector<std::string>;
using fx::test::errorIds;

namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// prepass writes depth, opaque modifies it, transparent reads the opaque pass's version; one
// transparent-declared-early reader sees the pre-pass's.
GraphBuilder depthPrepass() {
  GraphBuilder b;
  b.res("depth", Format::depth32f).res("color").res("probe");
  b.pass("prepass", {}, {"depth"});
  b.pass("early", {"depth"}, {"probe"});
  b.pass("opaque", {}, {"color"}).modifies({"depth"});
  b.pass("transparent", {"depth", "probe"}, {}).modifies({"color"});
  b.pass("tonemap", {"color"}, {kOutput});
  b.output(kOutput);
  return b;
}

}  // namespace

TEST_CASE("versions: a modifier updates one texture; readers see the version declared before") {
  auto r = depthPrepass().compile();
  REQUIRE(r.ok());
  const Plan& plan = r.value();
  CHECK(passOrder(plan) == Lines{"prepass", "early", "opaque", "transparent", "tonemap"});
  const PlanResource& depth = resource(plan, "depth");
  REQUIRE(depth.versions.size() == 2);
  CHECK(depth.versions[0].how == PlanVersion::How::write);
  CHECK(depth.versions[0].writer == 0);
  CHECK(depth.versions[0].readers == std::vector<int>{1});
  CHECK(depth.versions[1].how == PlanVersion::How::modify);
  CHECK(depth.versions[1].writer == 2);
  CHECK(depth.versions[1].readers == std::vector<int>{3});
  CHECK(plan.versionReadBy(plan.findResource("depth"), 3) == 1);
  CHECK(plan.versionReadBy(plan.findResource("depth"), 2) == 0);  // the modifier reads @0
  CHECK(depth.first == 0);
  CHECK(depth.last == 3);
  CHECK(resource(plan, "color").versions.size() == 2);
  for (const PlanPass& p : plan.passes) CHECK_FALSE(p.culled);
}

TEST_CASE("versions: a reader declared before a modifier is ordered before it") {
  GraphBuilder b;
  b.res("a");
  b.pass("touch", {}, {}).modifies({"a"});
  b.pass("make", {}, {"a"});
  b.pass("final", {"a"}, {kOutput});
  b.output(kOutput);
  // 'touch' is declared before 'make', yet it modifies make's version 0; final reads @1.
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passOrder(r.value()) == Lines{"make", "touch", "final"});
  CHECK(resource(r.value(), "a").versions[1].readers == std::vector<int>{2});
}

TEST_CASE("versions: an import's incoming contents are read by passes declared before its writer") {
  GraphBuilder b;
  b.res("kept");
  b.pass("keep", {kSceneColor}, {"kept"});
  b.pass("scene", {}, {kSceneColor}).kind(PassKind::scene);
  b.pass("grade", {kSceneColor, "kept"}, {kOutput});
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  const Plan& plan = r.value();
  CHECK(passOrder(plan) == Lines{"keep", "scene", "grade"});
  const PlanResource& color = resource(plan, kSceneColor);
  REQUIRE(color.versions.size() == 2);
  CHECK(color.versions[0].how == PlanVersion::How::incoming);
  CHECK(color.versions[0].readers == std::vector<int>{0});
  CHECK(color.versions[1].how == PlanVersion::How::write);
  CHECK(color.versions[1].readers == std::vector<int>{2});
  CHECK(has(planToText(plan), "scene.color@0 (incoming)"));
  CHECK(has(planToText(plan), "scene.color@1"));

  // Declared after the scene pass, every reader sees this frame's drawing and nothing changes.
  GraphBuilder after;
  after.pass("scene", {}, {kSceneColor}).kind(PassKind::scene);
  after.pass("grade", {kSceneColor}, {kOutput});
  after.output(kOutput);
  auto plain = after.compile();
  REQUIRE(plain.ok());
  CHECK(resource(plain.value(), kSceneColor).versions.empty());
  CHECK_FALSE(planToJson(plain.value())["resources"][0].contains("versions"));
}

TEST_CASE("versions: a modification nothing reads is culled, and the output is the last version") {
  GraphBuilder b;
  b.res("lit");
  b.pass("light", {kSceneColor}, {"lit"});
  b.pass("tonemap", {"lit"}, {kOutput});
  b.pass("overlay", {}, {}).modifies({"lit"});
  b.pass("ui", {}, {}).modifies({kOutput});
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passNamed(r.value(), "overlay").culled);
  CHECK_FALSE(passNamed(r.value(), "ui").culled);
  CHECK_FALSE(passNamed(r.value(), "tonemap").culled);
}

TEST_CASE("versions: errors name the passes and suggest modifies or history") {
  GraphBuilder two;
  two.res("a");
  two.pass("first", {}, {"a"});
  two.pass("second", {}, {"a"});
  two.output("a");
  auto r = two.compile();
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.errors().size() == 1);
  const std::string& m = r.errors()[0].message;
  CHECK(has(m, "'first'"));
  CHECK(has(m, "'second'"));
  CHECK(has(m, "\"modifies\""));
  CHECK(has(m, "history"));

  GraphBuilder bad;
  bad.history("h").res("x").res("y");
  bad.pass("taa", {kSceneColor, "h"}, {"h"});
  bad.pass("sharpen", {}, {"y"}).modifies({"h"});
  bad.pass("touch", {}, {}).modifies({"x"});
  bad.pass("both", {"y"}, {}).modifies({"y"});
  bad.pass("final", {"h", "y"}, {kOutput});
  bad.output(kOutput);
  auto e = bad.compile();
  REQUIRE_FALSE(e.ok());
  CHECK(errorIds(e.errors()) == Lines{bad.at("sharpen") + "graph_modify_history",
                                      bad.at("touch") + "graph_modify_unwritten",
                                      bad.at("both") + "graph_listed_twice"});
}

TEST_CASE("notes: a culled pass writing only imports is warned about; a dead history loop noted") {
  GraphBuilder b;
  b.imported("ui.overlay", Format::rgba8).history("h");
  b.pass("scene", {}, {kSceneDepth}).kind(PassKind::scene);  // exempt: the scene's rule
  b.pass("overlay", {}, {"ui.overlay"});
  b.pass("loop", {"h"}, {"h"});
  b.pass("final", {kSceneColor}, {kOutput});
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  const Plan& plan = r.value();
  REQUIRE(plan.notes.size() == 2);
  CHECK(plan.notes[0].kind == PlanNote::Kind::warning);
  CHECK(has(plan.notes[0].text, "pass 'overlay' writes only imports ('ui.overlay')"));
  CHECK(plan.notes[0].loc.line == b.lineOf("overlay"));
  CHECK(plan.notes[1].kind == PlanNote::Kind::note);
  CHECK(has(plan.notes[1].text, "history resource 'h' is culled with its loop"));
  CHECK(has(planToText(plan), "  warning: pass 'overlay'"));
  CHECK(planToJson(plan)["notes"][1]["kind"] == "note");

  // Listed in outputs, or a side effect, the same pass is kept and nothing is said.
  b.output("ui.overlay");
  auto kept = b.compile();
  REQUIRE(kept.ok());
  CHECK_FALSE(passNamed(kept.value(), "overlay").culled);
  CHECK(kept.value().notes.size() == 1);
}

TEST_CASE("plan dot: versions are nodes of their own; mode and bounds are on the pass") {
  auto r = depthPrepass().compile();
  REQUIRE(r.ok());
  Plan plan = r.value();
  plan.passes[4].mode = PassMode::compute;
  plan.passes[3].bounds = fx::PixelRect{2, 3, 12, 7};
  const std::string dot = planToDot(plan);
  const std::string depth = "r" + std::to_string(plan.findResource("depth"));
  CHECK(has(dot, "  " + depth + "v0 [label=\"depth@0\\ndepth32f 1920x1080\\nwrite\\nphysical #"));
  CHECK(has(dot, "  " + depth + "v1 [label=\"depth@1\\ndepth32f 1920x1080\\nmodify\\nphysical #"));
  CHECK(has(dot, "  " + depth + "v0 -> p2 [label=\"modifies\"];\n"));
  CHECK(has(dot, "  p2 -> " + depth + "v1 [style=bold];\n"));
  CHECK(has(dot, "  " + depth + "v1 -> p3;\n"));
  CHECK(has(dot, "  p0 -> " + depth + "v0;\n"));
  CHECK(has(dot, "4: tonemap\\nfullscreen\\ncompute"));
  CHECK(has(dot, "\\nbounds 10x4 at 2,3"));
}
