// Validation: every error the compiler reports, with its exact message and location.
#include <doctest/doctest.h>

#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::errorStrings;
using fx::graph::test::GraphBuilder;

namespace {

// The single error of a compile that must fail.
std::string onlyError(const GraphBuilder& b) {
  auto r = b.compile();
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.errors().size() == 1);
  return r.errors().front().str();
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
  CHECK(onlyError(b) == b.where("p") +
                            "pass 'p' reads 'a', which no pass writes and which is "
                            "not imported");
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
  CHECK(errorStrings(r) ==
        std::vector<std::string>{b.where("p") + "pass 'p' reads undeclared resource 'nope'",
                                 b.where("p") + "pass 'p' writes undeclared resource 'missing'"});
}

TEST_CASE("validate: two writers") {
  GraphBuilder b;
  b.res("x").pass("a", {}, {"x"}).pass("b", {}, {"x"}).output("x");
  CHECK(onlyError(b) == b.where("b") + "resource 'x' is written by both 'a' and 'b'");
}

TEST_CASE("validate: reading and writing the same resource") {
  GraphBuilder b;
  b.res("x").res("y").pass("a", {}, {"x"}).pass("self", {"x"}, {"x", "y"}).output("y");
  auto r = b.compile();
  // The second writer is the problem reported; its read of x is then an ordinary read.
  CHECK(errorStrings(r) == std::vector<std::string>{
                               b.where("self") + "resource 'x' is written by both 'a' and 'self'"});

  GraphBuilder c;
  c.res("x").pass("self", {"x"}, {"x"}).output("x");
  CHECK(onlyError(c) ==
        c.where("self") +
            "pass 'self' reads and writes 'x'; mark it history or write a new resource");
}

TEST_CASE("validate: a history resource may be read and written by one pass") {
  GraphBuilder b;
  b.history("acc").res("o").pass("taa", {"scene.color", "acc"}, {"acc", "o"}).output("o");
  CHECK(b.compile().ok());
}

TEST_CASE("validate: history without a writer") {
  GraphBuilder b;
  b.history("h").res("o").pass("p", {"h"}, {"o"}).output("o");
  CHECK(onlyError(b) ==
        b.where("h") + "history resource 'h' has no writer; a history resource needs exactly one");
}

TEST_CASE("validate: imported history") {
  GraphBuilder b;
  b.imported("h").res("o").pass("p", {"h"}, {"o", "h"}).output("o");
  b.graph().resources[0].history = true;
  CHECK(onlyError(b) == b.where("h") +
                            "resource 'h' cannot be both imported and history: history textures "
                            "are owned by the plan");
}

TEST_CASE("validate: duplicate names") {
  GraphBuilder b;
  b.res("x").res("x").pass("p", {}, {"x"}).pass("p", {"x"}, {"output"}).output("output");
  auto r = b.compile();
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
  CHECK(onlyError(b) == b.where("p") + "pass 'p' reads 'a' twice");
}

TEST_CASE("validate: empty names") {
  GraphBuilder b;
  b.res("").res("o").pass("", {}, {"o"}).output("o");
  auto errors = errorStrings(b.compile());
  CHECK(errors == std::vector<std::string>{"test.graph:1:1: error: resource with an empty name",
                                           "test.graph:3:1: error: pass with an empty name"});
}

TEST_CASE("validate: a pass with no writes and no side effect") {
  GraphBuilder b;
  b.res("o").pass("idle", {"scene.color"}, {}).pass("p", {}, {"o"}).output("o");
  CHECK(onlyError(b) == b.where("idle") +
                            "pass 'idle' writes nothing and has no side effect, so it can never "
                            "run; give it a write or mark it side_effect");

  GraphBuilder c;  // with a side effect it is fine
  c.pass("readback", {"scene.color"}, {}).sideEffect();
  CHECK(c.compile().ok());
}

TEST_CASE("validate: outputs") {
  GraphBuilder b;
  b.res("never").res("o").pass("p", {}, {"o"}).output("o").output("ghost").output("never");
  auto errors = errorStrings(b.compile());
  CHECK(errors ==
        std::vector<std::string>{"test.graph: error: output 'ghost' is not a declared resource",
                                 b.where("never") + "output 'never' is never written"});
}

TEST_CASE("validate: unknown format") {
  GraphBuilder b;
  b.res("o").pass("p", {}, {"o"}).output("o");
  b.graph().resources[0].format = Format(200);
  CHECK(onlyError(b) == b.where("o") + "resource 'o' has an unknown format (200)");
}

TEST_CASE("validate: viewport out of range") {
  GraphBuilder b;
  b.res("o").pass("p", {}, {"o"}).output("o");
  b.viewport(0, 1080);  // options of 0 mean "the graph's own viewport"
  auto r = b.compile();
  CHECK(errorStrings(r) ==
        std::vector<std::string>{"test.graph: error: viewport 0x1080 is out of range (1 to 16384 "
                                 "per side)"});
  CHECK(errorStrings(b.compile(16385, 2)).size() == 1);
  CHECK(b.compile(16384, 1).ok());
}

TEST_CASE("validate: a cycle names its passes in order") {
  GraphBuilder b;
  b.res("x").res("y").res("z").res("o");
  b.pass("a", {"z"}, {"x"}).pass("b", {"x"}, {"y"}).pass("c", {"y"}, {"z", "o"}).output("o");
  CHECK(onlyError(b) == b.where("a") + "cycle: a -> b -> c -> a");
}

TEST_CASE("validate: every cycle is reported, downstream passes are not") {
  GraphBuilder b;
  b.res("x").res("y").res("u").res("v").res("o");
  b.pass("d", {"v"}, {"u"}).pass("e", {"u"}, {"v"});       // cycle 1
  b.pass("a", {"y"}, {"x"}).pass("b", {"x", "v"}, {"y"});  // cycle 2, fed by cycle 1
  b.pass("after", {"y"}, {"o"}).output("o");               // blocked, but not on a cycle
  auto errors = errorStrings(b.compile());
  CHECK(errors == std::vector<std::string>{b.where("d") + "cycle: d -> e -> d",
                                           b.where("a") + "cycle: a -> b -> a"});
}

TEST_CASE("validate: the shortest cycle through the first pass is named") {
  GraphBuilder b;
  b.res("x").res("y").res("z").res("w");
  // a -> b -> a and a -> c -> d -> a share a; the 2-cycle is reported.
  b.pass("a", {"y", "w"}, {"x"}).pass("c", {"x"}, {"z"}).pass("d", {"z"}, {"w"});
  b.pass("b", {"x"}, {"y"}).sideEffect();
  CHECK(onlyError(b) == b.where("a") + "cycle: a -> b -> a");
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
  auto errors = errorStrings(b.compile());
  CHECK(errors ==
        std::vector<std::string>{
            "test.graph:2:1: error: resource 'bad' has scale -1x-1; a scale must be greater than 0",
            "test.graph:3:1: error: resource 'a' is declared twice (first declared at line 1)",
            "test.graph:4:1: error: pass 'p' reads undeclared resource 'nope'",
            "test.graph:5:1: error: resource 'a' is written by both 'p' and 'q'"});
}
