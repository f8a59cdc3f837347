// Culling: what reaches an output or a side effect lives; everything else is flagged culled.
#include <doctest/doctest.h>

#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::GraphBuilder;
using fx::graph::test::passNamed;
using fx::graph::test::resource;

TEST_CASE("cull: a dead branch is culled transitively") {
  GraphBuilder b;
  b.res("a").res("d1").res("d2");
  b.pass("main", {"scene.color"}, {"a"}).pass("final", {"a"}, {"output"});
  b.pass("dead1", {"a"}, {"d1"}).pass("dead2", {"d1"}, {"d2"}).output("output");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK_FALSE(passNamed(r.value(), "main").culled);
  CHECK_FALSE(passNamed(r.value(), "final").culled);
  CHECK(passNamed(r.value(), "dead1").culled);
  CHECK(passNamed(r.value(), "dead2").culled);
  CHECK(resource(r.value(), "d1").culled);
  CHECK(resource(r.value(), "d2").culled);
  CHECK(resource(r.value(), "d1").physical == -1);
  CHECK(resource(r.value(), "d1").first == -1);
  CHECK_FALSE(resource(r.value(), "a").culled);
}

TEST_CASE("cull: a feeder used only by dead passes dies with them") {
  GraphBuilder b;
  b.res("f").res("d").res("o");
  b.pass("feeder", {}, {"f"}).pass("dead", {"f"}, {"d"}).pass("live", {}, {"o"}).output("o");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passNamed(r.value(), "feeder").culled);
  CHECK(passNamed(r.value(), "dead").culled);
  CHECK(r->physical.size() == 1);
}

TEST_CASE("cull: a live pass keeps all its outputs, even unused ones") {
  GraphBuilder b;
  b.res("used").res("spare");
  b.pass("two", {}, {"used", "spare"}).pass("final", {"used"}, {"output"}).output("output");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK_FALSE(resource(r.value(), "spare").culled);
  CHECK(resource(r.value(), "spare").physical >= 0);
  CHECK(resource(r.value(), "spare").physical != resource(r.value(), "used").physical);
  CHECK(resource(r.value(), "spare").first == 0);
  CHECK(resource(r.value(), "spare").last == 0);
}

TEST_CASE("cull: side-effect passes are roots") {
  GraphBuilder b;
  b.res("a");
  b.pass("make", {"scene.depth"}, {"a"}).pass("readback", {"a"}, {}).sideEffect();
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK_FALSE(passNamed(r.value(), "make").culled);
  CHECK_FALSE(passNamed(r.value(), "readback").culled);
  CHECK(resource(r.value(), "a").last == 1);
  CHECK(r->sceneBuffers == std::vector<std::string>{"scene.depth"});
}

TEST_CASE("cull: no outputs and no side effects culls everything") {
  GraphBuilder b;
  b.res("a").pass("p", {}, {"a"});
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(r->passes[0].culled);
  CHECK(r->physical.empty());
  CHECK(r->physicalBytes == 0);
}

TEST_CASE("cull: a history writer lives when its value is read") {
  GraphBuilder b;
  b.history("h").res("o");
  b.pass("use", {"h"}, {"o"}).pass("feed", {"scene.color"}, {"h"}).output("o");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK_FALSE(passNamed(r.value(), "feed").culled);
  CHECK(resource(r.value(), "h").physical >= 0);
}

TEST_CASE("cull: a feedback loop that nothing reads is culled") {
  GraphBuilder b;
  b.history("h").res("o");
  b.pass("loop", {"h"}, {"h"}).pass("out", {}, {"o"}).output("o");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passNamed(r.value(), "loop").culled);
  CHECK(resource(r.value(), "h").culled);
  CHECK(r->physical.size() == 1);
}

TEST_CASE("cull: the scene buffers are those live passes read") {
  GraphBuilder b;
  b.res("a").res("dead");
  b.pass("scene", {}, {"scene.color", "scene.depth", "scene.velocity"}).kind(PassKind::scene);
  b.pass("dof", {"scene.color", "scene.depth"}, {"a"}).pass("final", {"a"}, {"output"});
  b.pass("motion", {"scene.velocity", "scene.normal"}, {"dead"}).output("output");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(r->sceneBuffers == std::vector<std::string>{"scene.color", "scene.depth"});
  CHECK(resource(r.value(), "scene.velocity").culled == false);  // the live scene pass writes it
  CHECK(resource(r.value(), "scene.normal").culled);
  CHECK(resource(r.value(), "scene.color").physical == -1);
}
