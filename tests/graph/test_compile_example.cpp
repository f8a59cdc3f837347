// The worked example of docs/compiler.md, checked number by number so the doc cannot drift.
#include <doctest/doctest.h>

#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::GraphBuilder;
using fx::graph::test::passOrder;
using fx::graph::test::resource;

TEST_CASE("docs/compiler.md worked example") {
  GraphBuilder b;
  b.viewport(1920, 1080);
  b.res("bright", Format::rgba16f, 0.5).relative("half", Format::rgba16f, "bright", 0.5);
  b.relative("bloom", Format::rgba16f, "bright", 1.0).res("viz", Format::rgba8, 0.25);
  b.res("lit").res("blur.h", Format::rgba16f, 0.5).res("blur.v", Format::rgba16f, 0.5);
  b.pass("scene", {}, {"scene.color", "scene.depth"}).kind(PassKind::scene);
  b.pass("extract", {"scene.color"}, {"bright"});
  b.pass("down", {"bright"}, {"half"});
  b.pass("debug", {"half"}, {"viz"});
  b.pass("up", {"half", "bright"}, {"bloom"});
  b.pass("combine", {"scene.color", "bloom"}, {"lit"});
  b.pass("blur/h", {"lit"}, {"blur.h"});
  b.pass("blur/v", {"blur.h"}, {"blur.v"});
  b.pass("composite", {"lit", "blur.v"}, {"output"}).output("output");

  auto r = b.compile();
  REQUIRE(r.ok());
  const Plan& p = r.value();
  CHECK(passOrder(p) == std::vector<std::string>{"scene", "extract", "down", "debug", "up",
                                                 "combine", "blur/h", "blur/v", "composite"});
  CHECK(p.passes[3].culled);
  CHECK(resource(p, "viz").culled);

  struct Row {
    const char* name;
    int w, h, first, last, physical;
  };
  for (const Row& row : {Row{"bright", 960, 540, 1, 4, 0}, Row{"half", 480, 270, 2, 4, 1},
                         Row{"bloom", 960, 540, 4, 5, 2}, Row{"lit", 1920, 1080, 5, 8, 3},
                         Row{"blur.h", 960, 540, 6, 7, 0}, Row{"blur.v", 960, 540, 7, 8, 2},
                         Row{"scene.color", 1920, 1080, 0, 5, -1}}) {
    CAPTURE(row.name);
    const PlanResource& res = resource(p, row.name);
    CHECK(res.width == row.w);
    CHECK(res.height == row.h);
    CHECK(res.first == row.first);
    CHECK(res.last == row.last);
    CHECK(res.physical == row.physical);
  }
  REQUIRE(p.physical.size() == 4);
  CHECK(p.physicalBytes == 25920000);
  CHECK(p.unaliasedBytes == 34214400);
  CHECK(p.sceneBuffers == std::vector<std::string>{"scene.color"});
}
