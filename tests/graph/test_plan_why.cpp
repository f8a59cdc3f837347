// `fxgraph plan --why NAME` (engine/graph/plan_why.h): the chain of reasons for a culled pass,
// the path to a root for a kept one, and a resource's texture and why others do not share it.
#include <doctest/doctest.h>

#include "engine/graph/plan_why.h"
#include "tests/error_id_lists.h"
#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::GraphBuilder;
using Lines = std::vector<std::string>;

namespace {

// s -> a -> b -> fin (output); a -> dbg1 -> dbg2 (culled); shot reads A as a side effect; c
// reuses B's texture after B's last reader.
Plan planWithCulledBranch() {
  GraphBuilder b;
  b.res("A").res("B").res("C").res("D1").res("D2");
  b.pass("s", {}, {kSceneColor}).kind(PassKind::scene);
  b.pass("a", {kSceneColor}, {"A"});
  b.pass("b", {"A"}, {"B"});
  b.pass("dbg1", {"A"}, {"D1"});
  b.pass("dbg2", {"D1"}, {"D2"});
  b.pass("c", {"B"}, {"C"});
  b.pass("fin", {"C"}, {kOutput});
  b.pass("shot", {"A"}, {}).sideEffect();
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  return r.value();
}

std::string why(const Plan& plan, const std::string& name) {
  auto r = explainInPlan(plan, name);
  REQUIRE(r.ok());
  return r.value();
}

}  // namespace

TEST_CASE("why: a culled pass, with the chain of reasons") {
  const Plan plan = planWithCulledBranch();
  CHECK(why(plan, "dbg1") ==
        "pass 'dbg1' (#3) is culled: nothing that reaches an output or a side effect reads what "
        "it writes\n"
        "  'D1' is read by 'dbg2' (#4), which is culled:\n"
        "    'D2' is read by no pass\n");
}

TEST_CASE("why: a kept pass, with one path to its root") {
  const Plan plan = planWithCulledBranch();
  CHECK(why(plan, "b") ==
        "pass 'b' (#2) runs:\n"
        "  it writes 'B', read by 'c' (#5), which runs:\n"
        "    it writes 'C', read by 'fin' (#6), which runs:\n"
        "      it writes output 'output'\n");
  CHECK(why(plan, "shot") == "pass 'shot' (#7) runs:\n  it is a side effect\n");
}

TEST_CASE("why: a resource's texture, who shares it and why the others do not") {
  const Plan plan = planWithCulledBranch();
  // A lives 1..7 (the side effect reads it last); B 2..5; C 5..6, so C cannot take B's texture
  // (both are used at pass 5) and every same-descriptor resource overlaps A.
  const std::string a = why(plan, "A");
  CHECK(a.rfind("resource 'A' (rgba16f 1920x1080): lifetime 1..7\n  physical #0, its own\n", 0) ==
        0);
  CHECK(a.find("  'B' (2..5) does not: both are alive at pass 2\n") != std::string::npos);
  CHECK(a.find("  'C' (5..6) does not: both are alive at pass 5\n") != std::string::npos);
  CHECK(why(plan, "D2")
            .rfind("resource 'D2' (rgba16f 1920x1080) is culled: no live pass reads "
                   "or writes it\n  written by 'dbg2' (#4), which is culled:\n",
                   0) == 0);
  CHECK(why(plan, kOutput).find("imported: owned outside the graph") != std::string::npos);
}

TEST_CASE("why: a name that is both, and a name that is neither") {
  GraphBuilder b;
  b.res("blur");
  b.pass("blur", {kSceneColor}, {"blur"});
  b.pass("fin", {"blur"}, {kOutput});
  b.output(kOutput);
  auto r = b.compile();
  REQUIRE(r.ok());
  const std::string both = why(r.value(), "blur");
  CHECK(both.rfind("pass 'blur' (#0) runs:\n", 0) == 0);
  CHECK(both.find("resource 'blur' (rgba16f 1920x1080): lifetime 0..1\n") != std::string::npos);

  auto bad = explainInPlan(r.value(), "blurr");
  REQUIRE_FALSE(bad.ok());
  CHECK(fx::test::errorIds(bad.errors()) == Lines{"graph_why_unknown"});
  CHECK(bad.errors()[0].message.find("did you mean 'blur'?") != std::string::npos);
}
