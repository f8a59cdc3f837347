// Raw graph files (docs/graph-format.md): parse, compile, and write the plan in every form
// `fxgraph plan` prints. The loader's two readers are also checked against each other: where the
// fast one (graph::readGraphFast) takes an input, the Document reader must take it too and give
// the same Graph, or the harness aborts (a finding).
#include <cstdlib>

#include "engine/core/json_doc.h"
#include "engine/graph/graph_file.h"
#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/graph/graph_compare.h"

namespace {

void checkReadersAgree(const std::string& text, const std::string& file) {
  const auto fast = fx::graph::readGraphFast(text, file);
  if (!fast) return;
  auto doc = fx::json::Document::parse(text, file);
  if (!doc) std::abort();
  auto slow = fx::graph::graphFromDocument(doc.value());
  if (!slow || !fx::graph::test::graphDifference(*fast, slow.value()).empty()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fx::fuzz::text(data, size);
  checkReadersAgree(text, "fuzz.graph.json");
  auto graph = fx::graph::parseGraph(text, "fuzz.graph.json");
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
