// Loading graph files of 100,000 passes: a document builder and object type with linear cost
// (docs/benchmarks.md, "Loading large graph files"). Time is measured in the benchmark, never
// here; these check that such files load and compile, minified (one line) and indented, with
// locations still exact at the far end.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "engine/core/error_ids.h"
#include "engine/graph/graph_file.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_text.h"

namespace {

// The graph tools/make-long-graph.py writes: pass i reads t(i-1) and writes t(i), the last one
// writes "output"; every t(i) is declared under "resources".
std::string longGraph(int n, bool indented) {
  const std::string nl = indented ? "\n  " : "", sp = indented ? " " : "";
  std::string s = "{" + nl + "\"viewport\":" + sp + "[64, 64]," + nl + "\"resources\":" + sp + "{";
  for (int i = 1; i < n; ++i)
    s += (i > 1 ? "," : "") + nl + sp + "\"t" + std::to_string(i) + "\":" + sp +
         "{\"format\":" + sp + "\"rgba16f\"}";
  s += "}," + nl + "\"passes\":" + sp + "[";
  for (int i = 1; i <= n; ++i) {
    const std::string in = i == 1 ? "scene.color" : "t" + std::to_string(i - 1);
    const std::string out = i == n ? "output" : "t" + std::to_string(i);
    s += (i > 1 ? "," : "") + nl + sp + "{\"name\":" + sp + "\"p" + std::to_string(i) + "\"," + sp +
         "\"reads\":" + sp + "[\"" + in + "\"]," + sp + "\"writes\":" + sp + "[\"" + out + "\"]}";
  }
  return s + "]," + nl + "\"outputs\":" + sp + "[\"output\"]" + (indented ? "\n" : "") + "}";
}

void checkLoads(int n, bool indented) {
  const std::string text = longGraph(n, indented);
  auto graph = fx::graph::parseGraph(text, "long.graph.json");
  REQUIRE_MESSAGE(graph.ok(), fx::errorText(graph));
  REQUIRE(graph->passes.size() == size_t(n));
  REQUIRE(graph->resources.size() >= size_t(n - 1));
  // The last pass's location is the '{' that starts it, however far into the line.
  const fx::SourceLoc last = graph->passes.back().loc;
  const size_t offset = text.rfind("{\"name\"");
  const size_t lineStart = text.rfind('\n', offset);
  CHECK(last.col == int(offset - (lineStart == std::string::npos ? 0 : lineStart + 1)) + 1);
  auto plan = fx::graph::compile(graph.value());
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  CHECK(plan->passes.size() == size_t(n));
}

}  // namespace

TEST_CASE("graph file: 100,000 passes on one line load and compile") { checkLoads(100000, false); }

TEST_CASE("graph file: 100,000 passes indented load and compile") { checkLoads(100000, true); }

TEST_CASE("graph file: a typo in the last of 100,000 passes is reported where it is") {
  std::string text = longGraph(100000, false);
  const size_t at = text.rfind("\"reads\"");
  text.replace(at, 7, "\"raeds\"");
  auto graph = fx::graph::parseGraph(text, "long.graph.json");
  REQUIRE_FALSE(graph.ok());
  CHECK(graph.errors()[0].loc.line == 1);
  CHECK(graph.errors()[0].loc.col == int(at) + 1);
  CHECK(graph.errors()[0].message.find("did you mean 'reads'") != std::string::npos);
}

TEST_CASE("plan text: a pass reading 100,000 resources lists 16 and counts the rest") {
  // Before, the reads cell listed every name and the table padded every other row to its width:
  // the text plan of this graph grew past 12 GB.
  const int n = 100000;
  std::string text = R"({"viewport": [64, 64], "resources": {)";
  for (int i = 0; i < n; ++i)
    text += (i ? "," : "") + std::string("\"r") + std::to_string(i) + R"(":{"format":"r8"})";
  text += R"(}, "passes": [)";
  for (int i = 0; i < n; ++i)
    text += R"({"name":"w)" + std::to_string(i) + R"(","writes":["r)" + std::to_string(i) + "\"]},";
  text += R"({"name": "join", "reads": [)";
  for (int i = 0; i < n; ++i)
    text += (i ? "," : "") + std::string("\"r") + std::to_string(i) + "\"";
  text += R"(], "writes": ["output"]}], "outputs": ["output"]})";
  auto graph = fx::graph::parseGraph(text, "fan_in.graph.json");
  REQUIRE_MESSAGE(graph.ok(), fx::errorText(graph));
  auto plan = fx::graph::compile(graph.value());
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  const std::string out = fx::graph::planToText(plan.value());
  size_t longest = 0, joinLine = std::string::npos;
  for (size_t start = 0, end; start < out.size(); start = end + 1) {
    end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    longest = std::max(longest, end - start);
    if (out.compare(start, 8, "  100000") == 0) joinLine = start;
  }
  CHECK(longest < 1000);
  REQUIRE(joinLine != std::string::npos);
  const std::string line = out.substr(joinLine, out.find('\n', joinLine) - joinLine);
  CHECK_MESSAGE(line.find("r14, r15 and 99984 more") != std::string::npos, line);
  CHECK(line.find("r16") == std::string::npos);
}

TEST_CASE("graph file: 100,000 unknown names are reported, the first ones with a suggestion") {
  // Each unknown name's suggestion searched every known name: 100,000 typos among 100,000
  // resources were 10^10 comparisons. Only the errors that are printed get one now.
  std::string text = longGraph(100000, false);
  for (size_t at = text.find("\"reads\":[\"t"); at != std::string::npos;
       at = text.find("\"reads\":[\"t", at + 1))
    text[at + 10] = 'x';
  auto graph = fx::graph::parseGraph(text, "typos.graph.json");
  REQUIRE_FALSE(graph.ok());
  REQUIRE(graph.errors().size() == 99999);
  CHECK(graph.errors().front().id == fx::ErrorId::graph_unknown_resource);
  CHECK(graph.errors().front().message ==
        "pass 'p2' reads unknown resource 'x1'; did you mean 't1'?");
  CHECK(graph.errors().back().message == "pass 'p100000' reads unknown resource 'x99999'");
}
