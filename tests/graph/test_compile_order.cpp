// Ordering: Kahn's algorithm with a min-heap on declaration index.
#include <doctest/doctest.h>

#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::GraphBuilder;
using fx::graph::test::passOrder;
using Names = std::vector<std::string>;

TEST_CASE("order: declaration order when nothing forces otherwise") {
  GraphBuilder b;
  b.res("a").res("b").res("c");
  b.pass("p1", {}, {"a"}).pass("p2", {}, {"b"}).pass("p3", {"a", "b"}, {"c"}).output("c");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passOrder(r.value()) == Names{"p1", "p2", "p3"});
}

TEST_CASE("order: a reader declared before its writer runs after it") {
  GraphBuilder b;
  b.res("a").res("b").res("c");
  b.pass("late", {"b"}, {"c"}).pass("mid", {"a"}, {"b"}).pass("early", {}, {"a"}).output("c");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passOrder(r.value()) == Names{"early", "mid", "late"});
  CHECK(r->passes[0].declIndex == 2);
}

TEST_CASE("order: the lowest ready declaration index goes first") {
  // d0 is ready only after w; x (declared after d0, independent) must not jump ahead of w
  // if w comes first in declaration, and must stay behind d0's predecessors otherwise.
  GraphBuilder b;
  b.res("a").res("b").res("c").res("o");
  b.pass("d0", {"a"}, {"b"});  // waits for w
  b.pass("x", {}, {"c"});      // ready at once
  b.pass("w", {}, {"a"});      // ready at once
  b.pass("end", {"b", "c"}, {"o"}).output("o");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passOrder(r.value()) == Names{"x", "w", "d0", "end"});
}

TEST_CASE("order: culled passes are ordered too, flagged") {
  GraphBuilder b;
  b.res("a").res("dead").res("o");
  b.pass("deadpass", {"a"}, {"dead"}).pass("w", {}, {"a"}).pass("out", {"a"}, {"o"}).output("o");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passOrder(r.value()) == Names{"w", "deadpass", "out"});
  CHECK(r->passes[1].culled);
}

TEST_CASE("order: history reads impose no order") {
  GraphBuilder b;
  b.history("h").res("o");
  b.pass("reader", {"h"}, {"o"}).pass("writer", {"scene.color"}, {"h"}).output("o");
  auto r = b.compile();
  REQUIRE(r.ok());
  CHECK(passOrder(r.value()) == Names{"reader", "writer"});
  CHECK_FALSE(r->passes[1].culled);  // the history read keeps its writer alive
}

TEST_CASE("order: deterministic") {
  GraphBuilder b;
  b.res("a").res("b").res("c").res("d");
  b.pass("p", {}, {"a"}).pass("q", {}, {"b"}).pass("r", {"a", "b"}, {"c"});
  b.pass("s", {"b"}, {"d"}).output("c").output("d");
  auto r1 = b.compile();
  auto r2 = b.compile();
  REQUIRE(r1.ok());
  CHECK(passOrder(r1.value()) == passOrder(r2.value()));
  CHECK(passOrder(r1.value()) == Names{"p", "q", "r", "s"});
}
