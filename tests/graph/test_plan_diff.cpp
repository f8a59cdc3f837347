// The plan diff behind `fxgraph plan --check` and the golden tests.
#include <doctest/doctest.h>

#include <string>

#include "engine/graph/plan_diff.h"
#include "engine/graph/plan_json.h"
#include "tests/graph/graph_builder.h"  // prints string lists in failed checks
#include "tests/graph/plan_samples.h"

using namespace fx::graph;
using fx::graph::test::planPass;
using fx::graph::test::samplePlan;
using fx::json::Value;

TEST_CASE("plan diff: equal plans, and key order does not matter") {
  const Value plan = planToJson(samplePlan());
  CHECK(diffPlanJson(plan, plan).empty());
  Value reordered = Value::parse(R"({"memory": {"unaliased_bytes": 1, "physical_bytes": 2}})");
  CHECK(diffPlanJson(Value::parse(R"({"memory": {"physical_bytes": 2, "unaliased_bytes": 1}})"),
                     reordered)
            .empty());
}

TEST_CASE("plan diff: field changes name the pass or resource") {
  Plan changed = samplePlan();
  changed.passes[2].culled = false;
  changed.passes[1].reads = {1};
  changed.resources[1].physical = -1;
  changed.resources[4].physical = 0;
  changed.physicalBytes = 40960;
  changed.width = 128;
  CHECK(diffPlanJson(planToJson(samplePlan()), planToJson(changed)) ==
        std::vector<std::string>{
            "size: expected [64,32], got [128,32]",
            "passes[1] \"taa\": reads: expected [\"half\",\"taa\"], got [\"half\"]",
            "passes[2] \"debug\": culled: expected true, got false",
            "resources[1] \"half\": missing key \"physical\" (expected 0)",
            "resources[4] \"dead \"x\"\": unexpected key \"physical\" (got 0)",
            "memory.physical_bytes: expected 36864, got 40960",
        });
}

TEST_CASE("plan diff: passes matched by name report insertions, removals and order") {
  Plan changed = samplePlan();
  std::swap(changed.passes[0], changed.passes[1]);
  changed.passes.erase(changed.passes.begin() + 2);  // debug
  changed.passes.push_back(planPass("extra", "", {}, {}));
  CHECK(diffPlanJson(planToJson(samplePlan()), planToJson(changed)) ==
        std::vector<std::string>{
            "passes: missing \"debug\" (expected at [2])",
            "passes: unexpected \"extra\" at [3]",
            "passes: order differs: expected bright, taa, readback; got taa, bright, readback",
        });
}

TEST_CASE("plan diff: arrays without names compare by position") {
  Plan changed = samplePlan();
  changed.physical[1].bytes = 65536;
  changed.physical.pop_back();
  CHECK(diffPlanJson(planToJson(samplePlan()), planToJson(changed)) ==
        std::vector<std::string>{"physical: expected 2 elements, got 1"});
  changed = samplePlan();
  changed.physical[1].bytes = 65536;
  changed.physical[0].resources = {1, 2};
  CHECK(
      diffPlanJson(planToJson(samplePlan()), planToJson(changed)) ==
      std::vector<std::string>{"physical[0].resources: expected [\"half\"], got [\"half\",\"taa\"]",
                               "physical[1].bytes: expected 32768, got 65536"});
}

TEST_CASE("plan diff: type changes and top-level keys") {
  CHECK(diffPlanJson(Value::parse(R"({"a": 1, "b": [1]})"),
                     Value::parse(R"({"a": "1", "c": 2, "b": {}})")) ==
        std::vector<std::string>{"a: expected 1, got \"1\"", "b: expected [1], got {}",
                                 "plan: unexpected key \"c\" (got 2)"});
  CHECK(diffPlanJson(Value::parse("[]"), Value::parse("{}")) ==
        std::vector<std::string>{"plan: expected [], got {}"});
}
