// Validation: every error the compiler reports, with its catalogue id and location, and for a
// few the exact message.
#include <doctest/doctest.h>

#include "tests/error_id_lists.h"
#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::ErrorId;
using fx::graph::test::errorStrings;
using fx::graph::test::GraphBuilder;
using fx::test::errorIds;
using Lines = std::vector<std::string>;

namespace {

// The single error of a compile that must fail, as "file:line:col: id".
std::string onlyError(const GraphBuilder& b) {
  auto r = b.compile();
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.errors().size() == 1);
  return fx::test::idAt(r.errors().front());
}

}  // namespace

TEST_CASE("validate: a valid graph compiles") {
  GraphBuilder b;
  b.res("a").pass("p", {"scene.color"}, {"a"}).pass("q", {"a"}, {"output"}).output("output");
  CHECK(b.compile().ok());
}

TEST_CASE("validate: read of a resource nobody writes") {
  GraphBuilder b;
  b.res("a").res("b").pass("p", {"a"}, {"b"}).output("b");
  CHECK(onlyError(b) == b.at("p") + "graph_unwritten_read");
}

TEST_CASE("validate: an imported resource may be read without a writer") {
  GraphBuilder b;
  b.imported("lut").res("b").pass("p", {"lut"}, {"b"}).output("b");
  CHECK(b.compile().ok());
}

TEST_CASE("validate: undeclared resources") {
  GraphBuilder b;
  b.res("b").pass("p", {"nope"}, {"b", "missing"}).output("b");
  auto r = b.compile();
  CHECK(errorIds(r) ==
        Lines{b.at("p") + "graph_undeclared_resource", b.at("p") + "graph_undeclared_resource"});
}

TEST_CASE("validate: two writers") {
  GraphBuilder b;
  b.res("x").pass("a", {}, {"x"}).pass("b", {}, {"x"}).output("x");
  CHECK(onlyError(b) == b.at("b") + "graph_two_writers");
}

TEST_CASE("validate: reading and writing the same resource") {
  GraphBuilder b;
  b.res("x").res("y").pass("a", {}, {"x"}).pass("self", {"x"}, {"x", "y"}).output("y");
  auto r = b.compile();
  // The second writer is the problem reported; its read of x is then an ordinary read.
  CHECK(errorIds(r) == Lines{b.at("self") + "graph_two_writers"});

  GraphBuilder c;
  c.res("x").pass("self", {"x"}, {"x"}).output("x");
  CHECK(onlyError(c) == c.at("self") + "graph_self_dependency");
}

TEST_CASE("validate: a history resource may be read and written by one pass") {
  GraphBuilder b;
  b.history("acc").res("o").pass("taa", {"scene.color", "acc"}, {"acc", "o"}).output("o");
  CHECK(b.compile().ok());
}

TEST_CASE("validate: history without a writer") {
  GraphBuilder b;
  b.history("h").res("o").pass("p", {"h"}, {"o"}).output("o");
  CHECK(onlyError(b) == b.at("h") + "graph_history_no_writer");
}

TEST_CASE("validate: imported history") {
  GraphBuilder b;
  b.imported("h").res("o").pass("p", {"h"}, {"o", "h"}).output("o");
  b.graph().resources[0].history = true;
  CHECK(onlyError(b) == b.at("h") + "graph_history_imported");
}

TEST_CASE("validate: duplicate names") {
  GraphBuilder b;
  b.res("x").res("x").pass("p", {}, {"x"}).pass("p", {"x"}, {"output"}).output("output");
  auto r = b.compile();
  CHECK(errorIds(r) ==
        Lines{"test.graph:2:1: graph_duplicate_resource", "test.graph:4:1: graph_duplicate_pass"});
  auto errors = errorStrings(r);
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] ==
        "test.graph:2:1: error: resource 'x' is declared twice (first declared at "
        "line 1)");
  CHECK(errors[1] == "test.graph:4:1: error: pass 'p' is declared twice");
}

TEST_CASE("validate: a name listed twice in one pass") {
  GraphBuilder b;
  b.res("a").res("b").pass("w", {}, {"a"}).pass("p", {"a", "a"}, {"b"}).output("b");
  CHECK(onlyError(b) == b.at("p") + "graph_listed_twice");
}

TEST_CASE("validate: empty names") {
  GraphBuilder b;
  b.res("").res("o").pass("", {}, {"o"}).output("o");
  CHECK(errorIds(b.compile()) ==
        Lines{"test.graph:1:1: graph_empty_name", "test.graph:3:1: graph_empty_name"});
}

TEST_CASE("validate: a pass with no writes and no side effect") {
  GraphBuilder b;
  b.res("o").pass("idle", {"scene.color"}, {}).pass("p", {}, {"o"}).output("o");
  CHECK(onlyError(b) == b.at("idle") + "graph_no_writes");

  GraphBuilder c;  // with a side effect it is fine
  c.pass("readback", {"scene.color"}, {}).sideEffect();
  CHECK(c.compile().ok());
}

TEST_CASE("validate: outputs") {
  GraphBuilder b;
  b.res("never").res("o").pass("p", {}, {"o"}).output("o").output("ghost").output("never");
  CHECK(errorIds(b.compile()) ==
        Lines{"test.graph: graph_unknown_output", b.at("never") + "graph_output_never_written"});
}

TEST_CASE("validate: unknown format") {
  GraphBuilder b;
  b.res("o").pass("p", {}, {"o"}).output("o");
  b.graph().resources[0].format = Format(200);
  CHECK(onlyError(b) == b.at("o") + "graph_unknown_format");
}

TEST_CASE("validate: viewport out of range") {
  GraphBuilder b;
  b.res("o").pass("p", {}, {"o"}).output("o");
  b.viewport(0, 1080);  // options of 0 mean "the graph's own viewport"
  auto r = b.compile();
  CHECK(errorStrings(r) ==
        Lines{"test.graph: error: viewport 0x1080 is out of range (1 to 16384 per side)"});
  CHECK(errorIds(b.compile(16385, 2)) == Lines{"test.graph: graph_viewport_range"});
  CHECK(b.compile(16384, 1).ok());
}

TEST_CASE("validate: a cycle names its passes in order") {
  GraphBuilder b;
  b.res("x").res("y").res("z").res("o");
  b.pass("a", {"z"}, {"x"}).pass("b", {"x"}, {"y"}).pass("c", {"y"}, {"z", "o"}).output("o");
  CHECK(onlyError(b) == b.at("a") + "graph_cycle");
  CHECK(b.compile().error().message == "cycle: a -> b -> c -> a");
}

TEST_CASE("validate: every cycle is reported, downstream passes are not") {
  GraphBuilder b;
  b.res("x").res("y").res("u").res("v").res("o");
  b.pass("d", {"v"}, {"u"}).pass("e", {"u"}, {"v"});       // cycle 1
  b.pass("a", {"y"}, {"x"}).pass("b", {"x", "v"}, {"y"});  // cycle 2, fed by cycle 1
  b.pass("after", {"y"}, {"o"}).output("o");               // blocked, but not on a cycle
  auto errors = errorStrings(b.compile());
  CHECK(errors == Lines{b.where("d") + "cycle: d -> e -> d", b.where("a") + "cycle: a -> b -> a"});
}

TEST_CASE("validate: the shortest cycle through the first pass is named") {
  GraphBuilder b;
  b.res("x").res("y").res("z").res("w");
  // a -> b -> a and a -> c -> d -> a share a; the 2-cycle is reported.
  b.pass("a", {"y", "w"}, {"x"}).pass("c", {"x"}, {"z"}).pass("d", {"z"}, {"w"});
  b.pass("b", {"x"}, {"y"}).sideEffect();
  CHECK(onlyError(b) == b.at("a") + "graph_cycle");
  CHECK(b.compile().error().message == "cycle: a -> b -> a");
}

TEST_CASE("validate: a history read closes no cycle") {
  GraphBuilder b;
  b.history("h").res("x").res("o");
  b.pass("a", {"h"}, {"x"}).pass("b", {"x"}, {"h", "o"}).output("o");
  CHECK(b.compile().ok());
}

TEST_CASE("validate: all problems at once, sorted by location") {
  GraphBuilder b;
  b.res("a").res("bad", Format::rgba8, -1.0).res("a");
  b.pass("p", {"nope"}, {"a"}).pass("q", {}, {"a"}).output("a");
  CHECK(errorIds(b.compile()) ==
        Lines{"test.graph:2:1: size_scale_not_positive", "test.graph:3:1: graph_duplicate_resource",
              "test.graph:4:1: graph_undeclared_resource", "test.graph:5:1: graph_two_writers"});
  auto errors = errorStrings(b.compile());
  CHECK(errors ==
        std::vector<std::string>{
            "test.graph:2:1: error: resource 'bad' has scale -1x-1; a scale must be greater than 0",
            "test.graph:3:1: error: resource 'a' is declared twice (first declared at line 1)",
            "test.graph:4:1: error: pass 'p' reads undeclared resource 'nope'",
            "test.graph:5:1: error: resource 'a' is written by both 'p' and 'q', and nothing "
            "orders the two writes; if 'q' updates the other's result, list 'a' in its "
            "\"modifies\"; if it needs the previous frame's, mark 'a' history"});
}
