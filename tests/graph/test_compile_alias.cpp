// Lifetimes and physical allocation: who shares a texture, and what it costs.
#include <doctest/doctest.h>

#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::GraphBuilder;
using fx::graph::test::resource;

namespace {

// scene.color -> t0 -> t1 -> ... -> t(n-1) -> output, all full-screen rgba16f.
GraphBuilder chain(int n) {
  GraphBuilder b;
  for (int i = 0; i < n; ++i) b.res("t" + std::to_string(i));
  std::string prev = "scene.color";
  for (int i = 0; i < n; ++i) {
    std::string out = "t" + std::to_string(i);
    b.pass("p" + std::to_string(i), {prev}, {out});
    prev = out;
  }
  b.pass("final", {prev}, {"output"}).output("output");
  return b;
}

}  // namespace

TEST_CASE("lifetimes: first and last live users") {
  auto b = chain(3);
  auto r = b.compile(100, 100);
  REQUIRE(r.ok());
  CHECK(resource(r.value(), "t0").first == 0);
  CHECK(resource(r.value(), "t0").last == 1);
  CHECK(resource(r.value(), "t2").first == 2);
  CHECK(resource(r.value(), "t2").last == 3);
  CHECK(resource(r.value(), "scene.color").first == 0);
  CHECK(resource(r.value(), "scene.color").last == 0);
  CHECK(resource(r.value(), "output").first == 3);
}

TEST_CASE("alias: a linear chain ping-pongs between two textures") {
  auto b = chain(8);
  auto r = b.compile(1920, 1080);
  REQUIRE(r.ok());
  REQUIRE(r->physical.size() == 2);
  for (int i = 0; i < 8; ++i) CHECK(resource(r.value(), "t" + std::to_string(i)).physical == i % 2);
  CHECK(r->physical[0].resources == std::vector<int>{0, 2, 4, 6});
  const uint64_t tex = 1920ull * 1080 * 8;
  CHECK(r->physicalBytes == 2 * tex);
  CHECK(r->unaliasedBytes == 8 * tex);
  CHECK(resource(r.value(), "output").physical == -1);
}

TEST_CASE("alias: overlapping lifetimes never share") {
  GraphBuilder b;
  b.res("a").res("b").res("c");
  b.pass("pa", {}, {"a"}).pass("pb", {}, {"b"}).pass("pc", {"a", "b"}, {"c"});
  b.pass("final", {"c", "a"}, {"output"}).output("output");
  auto r = b.compile(64, 64);
  REQUIRE(r.ok());
  // a lives 0..3, b 1..2, c 2..3: all three overlap at pass 2.
  CHECK(r->physical.size() == 3);
}

TEST_CASE("alias: touching lifetimes do not share (last < first strictly)") {
  GraphBuilder b;
  b.res("a").res("b");
  b.pass("pa", {}, {"a"}).pass("pb", {"a"}, {"b"}).pass("final", {"b"}, {"output"});
  b.output("output");
  auto r = b.compile(8, 8);
  REQUIRE(r.ok());
  // a is 0..1 and b is 1..2: pass 1 reads a while writing b.
  CHECK(resource(r.value(), "a").physical != resource(r.value(), "b").physical);
}

TEST_CASE("alias: only equal descriptors share") {
  GraphBuilder b;
  b.res("a", Format::rgba16f).res("b", Format::rgba8).res("c", Format::rgba16f, 0.5);
  b.res("d", Format::rgba16f);
  b.pass("pa", {}, {"a"}).pass("pb", {"a"}, {"b"}).pass("pc", {"b"}, {"c"});
  b.pass("pd", {"c"}, {"d"}).pass("final", {"d"}, {"output"}).output("output");
  auto r = b.compile(64, 64);
  REQUIRE(r.ok());
  CHECK(r->physical.size() == 3);  // d reuses a's texture; b and c have their own
  CHECK(resource(r.value(), "d").physical == resource(r.value(), "a").physical);
}

TEST_CASE("alias: the lowest free id is reused") {
  GraphBuilder b;
  b.res("a").res("b").res("c").res("d");
  b.pass("pa", {}, {"a"}).pass("pb", {}, {"b"});
  b.pass("pc", {"a", "b"}, {"c"});  // a and b both end here
  b.pass("pd", {"c"}, {"d"}).pass("final", {"d"}, {"output"}).output("output");
  auto r = b.compile(16, 16);
  REQUIRE(r.ok());
  CHECK(resource(r.value(), "c").physical == 2);  // a and b end at pass 2, where c starts
  CHECK(resource(r.value(), "d").physical == 0);
}

TEST_CASE("alias: history is never shared, lives the whole frame and counts twice") {
  GraphBuilder b;
  b.history("acc").res("a").res("b");
  b.pass("pa", {"scene.color"}, {"a"}).pass("taa", {"a", "acc"}, {"acc", "b"});
  b.pass("final", {"b"}, {"output"}).output("output");
  auto r = b.compile(10, 10);
  REQUIRE(r.ok());
  const PlanResource& acc = resource(r.value(), "acc");
  CHECK(acc.first == 0);
  CHECK(acc.last == 2);
  const PhysicalTexture& tex = r->physical[size_t(acc.physical)];
  CHECK(tex.history);
  CHECK(tex.bytes == 2 * 10 * 10 * 8);
  CHECK(tex.resources == std::vector<int>{r->findResource("acc")});
  CHECK(r->unaliasedBytes == 2 * 800 + 800 + 800);
}

TEST_CASE("alias: a non-imported output lives to the end of the frame") {
  GraphBuilder b;
  b.res("a").res("early").res("b").res("c");
  b.pass("pa", {}, {"a"}).pass("pe", {"a"}, {"early"});
  b.pass("pb", {"a"}, {"b"}).pass("pc", {"b"}, {"c"}).output("early").output("c");
  auto r = b.compile(4, 4);
  REQUIRE(r.ok());
  CHECK(resource(r.value(), "early").last == 3);
  CHECK(resource(r.value(), "early").physical != resource(r.value(), "c").physical);
  CHECK(resource(r.value(), "early").physical != resource(r.value(), "b").physical);
}

TEST_CASE("alias: physical ids follow creation order") {
  auto b = chain(4);
  auto r = b.compile(32, 32);
  REQUIRE(r.ok());
  for (size_t i = 0; i < r->physical.size(); ++i) CHECK(r->physical[i].id == int(i));
}
