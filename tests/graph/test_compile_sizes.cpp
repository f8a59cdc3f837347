// Size resolution: viewport and relative scales, absolute sizes, rounding, and their errors.
#include <doctest/doctest.h>

#include <cmath>

#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::errorStrings;
using fx::graph::test::GraphBuilder;
using fx::graph::test::resource;

namespace {

// Every resource is written by one pass feeding the output, so all are live.
GraphBuilder& useAll(GraphBuilder& b) {
  std::vector<std::string> names;
  for (const ResourceDesc& r : b.graph().resources) names.push_back(r.name);
  b.pass("make", {}, names).sideEffect();
  return b;
}

std::pair<int, int> sizeOf(const Plan& p, const char* name) {
  const PlanResource& r = resource(p, name);
  return {r.width, r.height};
}

}  // namespace

TEST_CASE("sizes: viewport scales round down, never below 1") {
  GraphBuilder b;
  b.res("full").res("half", Format::rgba16f, 0.5).res("third", Format::rgba16f, 1.0 / 3.0);
  b.res("tiny", Format::rgba16f, 1e-6).res("wide", Format::rgba16f, 2.0, 0.25);
  auto r = useAll(b).compile(1919, 1081);
  REQUIRE(r.ok());
  CHECK(sizeOf(r.value(), "full") == std::pair{1919, 1081});
  CHECK(sizeOf(r.value(), "half") == std::pair{959, 540});
  CHECK(sizeOf(r.value(), "third") == std::pair{639, 360});
  CHECK(sizeOf(r.value(), "tiny") == std::pair{1, 1});
  CHECK(sizeOf(r.value(), "wide") == std::pair{3838, 270});
}

TEST_CASE("sizes: binary rounding is absorbed (0.1 * 30 is 3, not 2)") {
  GraphBuilder b;
  b.res("a", Format::rgba8, 0.1).res("b", Format::rgba8, 0.7);
  auto r = useAll(b).compile(30, 10);
  REQUIRE(r.ok());
  CHECK(sizeOf(r.value(), "a") == std::pair{3, 1});   // 0.1*30 = 2.9999999999999996
  CHECK(sizeOf(r.value(), "b") == std::pair{21, 7});  // 0.7*30 = 20.999999999999996
}

TEST_CASE("sizes: relative chains resolve like a mip pyramid") {
  GraphBuilder b;
  b.res("l0", Format::rgba16f, 0.5);
  for (int i = 1; i < 6; ++i)
    b.relative("l" + std::to_string(i), Format::rgba16f, "l" + std::to_string(i - 1), 0.5);
  auto r = useAll(b).compile(4097, 3);
  REQUIRE(r.ok());
  CHECK(sizeOf(r.value(), "l0") == std::pair{2048, 1});
  CHECK(sizeOf(r.value(), "l1") == std::pair{1024, 1});
  CHECK(sizeOf(r.value(), "l5") == std::pair{64, 1});
}

TEST_CASE("sizes: a relative size may name a resource declared later") {
  GraphBuilder b;
  b.relative("r", Format::rgba8, "base", 2.0).absolute("base", Format::rgba8, 7, 5);
  auto r = useAll(b).compile();
  REQUIRE(r.ok());
  CHECK(sizeOf(r.value(), "r") == std::pair{14, 10});
}

TEST_CASE("sizes: imported resources have viewport size unless declared otherwise") {
  GraphBuilder b;
  b.absolute("lut", Format::rgba8, 32, 1024).res("o");
  b.graph().resources[0].imported = true;
  b.pass("p", {"lut", "scene.depth"}, {"o"}).output("o");
  auto r = b.compile(640, 480);
  REQUIRE(r.ok());
  CHECK(sizeOf(r.value(), "lut") == std::pair{32, 1024});
  CHECK(sizeOf(r.value(), "scene.depth") == std::pair{640, 480});
  CHECK(resource(r.value(), "scene.depth").format == Format::depth32f);
}

TEST_CASE("sizes: the limit is inclusive") {
  GraphBuilder b;
  b.absolute("max", Format::r8, kMaxTextureSide, 1).res("double", Format::r8, 2.0);
  CHECK(useAll(b).compile(8192, 8192).ok());
}

TEST_CASE("sizes: errors") {
  SUBCASE("zero absolute size") {
    GraphBuilder b;
    b.absolute("z", Format::rgba8, 0, 5);
    CHECK(errorStrings(useAll(b).compile()) ==
          std::vector<std::string>{b.where("z") +
                                   "resource 'z' has size 0x5; each side must be at least 1"});
  }
  SUBCASE("scale zero or negative or NaN") {
    GraphBuilder b;
    b.res("zero", Format::rgba8, 0.0).res("neg", Format::rgba8, 1.0);
    b.graph().resources.back().size.scaleY = -2.0;
    b.relative("nan", Format::rgba8, "zero", std::nan(""));
    CHECK(errorStrings(useAll(b).compile()) ==
          std::vector<std::string>{
              b.where("zero") + "resource 'zero' has scale 0x0; a scale must be greater than 0",
              b.where("neg") + "resource 'neg' has scale 1x-2; a scale must be greater than 0",
              b.where("nan") + "resource 'nan' has scale nanxnan; a scale must be greater than 0"});
  }
  SUBCASE("over the limit after resolving") {
    GraphBuilder b;
    b.res("big", Format::rgba8, 9.0).absolute("abs", Format::rgba8, 16385, 4);
    b.relative("huge", Format::rgba8, "abs", 1e300, 1.0);
    CHECK(errorStrings(useAll(b).compile()) ==
          std::vector<std::string>{
              b.where("big") +
                  "resource 'big' resolves to 17280x9720, over the limit of 16384 per side",
              b.where("abs") +
                  "resource 'abs' resolves to 16385x4, over the limit of 16384 per side"});
  }
  SUBCASE("infinite scale") {
    GraphBuilder b;
    b.res("inf", Format::rgba8, HUGE_VAL, 1.0).res("huge", Format::rgba8, 1e300, 1.0);
    CHECK(errorStrings(useAll(b).compile()) ==
          std::vector<std::string>{
              b.where("inf") + "resource 'inf' has scale infx1; a scale must be greater than 0",
              b.where("huge") +
                  "resource 'huge' resolves to 1.92e+303x1080, over the limit of 16384 per side"});
  }
  SUBCASE("relative to an unknown resource") {
    GraphBuilder b;
    b.relative("r", Format::rgba8, "ghost", 0.5).relative("s", Format::rgba8, "r", 0.5);
    CHECK(errorStrings(useAll(b).compile()) ==
          std::vector<std::string>{b.where("r") +
                                   "resource 'r' is sized relative to unknown resource 'ghost'"});
  }
  SUBCASE("size cycle, reported once from its first-declared member") {
    GraphBuilder b;
    b.relative("x", Format::rgba8, "b", 1.0);  // depends on the cycle, not on it
    b.relative("a", Format::rgba8, "c", 1.0).relative("b", Format::rgba8, "a", 1.0);
    b.relative("c", Format::rgba8, "b", 1.0).relative("self", Format::rgba8, "self", 1.0);
    CHECK(errorStrings(useAll(b).compile()) ==
          std::vector<std::string>{b.where("a") + "size cycle: a -> c -> b -> a",
                                   b.where("self") + "size cycle: self -> self"});
  }
  SUBCASE("a bad viewport does not also fail every viewport-sized resource") {
    GraphBuilder b;
    b.res("a").res("b", Format::rgba8, 0.5);
    CHECK(errorStrings(useAll(b).compile(20000, 10)).size() == 1);
  }
}
