// Raw graph files (docs/graph-format.md): parse, compile, and write the plan in every form
// `fxgraph plan` prints.
#include "engine/graph/graph_file.h"
#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto graph = fx::graph::parseGraph(fx::fuzz::text(data, size), "fuzz.graph.json");
  fx::fuzz::consume(graph);
  if (!graph) return 0;
  auto plan = fx::graph::compile(graph.value());
  fx::fuzz::consume(plan);
  if (!plan) return 0;
  (void)fx::graph::planToText(plan.value());
  (void)fx::graph::planToJsonText(plan.value());
  (void)fx::graph::planToDot(plan.value());
  return 0;
}
