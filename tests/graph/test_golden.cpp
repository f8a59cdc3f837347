// Golden regression scenarios: tests/golden/NAME.graph.json compiled and compared with
// NAME.plan.json (exact JSON equality, a readable diff on failure) or, for error scenarios, with
// NAME.err (the exact expected error lines). Where NAME.descriptor.plan.json exists too, the
// scenario is also compiled with descriptor aliasing (`--alias descriptor`) and compared with it,
// so the two strategies' memory sits side by side. Goldens change only through
// tools/update-goldens.sh; this test never writes them.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/json_doc.h"
#include "engine/graph/graph_file.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_diff.h"
#include "engine/graph/plan_json.h"
#include "tests/test_files.h"

namespace fs = std::filesystem;
using namespace fx::graph;

namespace {

const fs::path kRoot = FXGRAPH_SOURCE_DIR;
const std::string kDir = "tests/golden";  // relative, as update-goldens.sh passes it to fxgraph

std::vector<std::string> scenarios() {
  std::vector<std::string> names;
  const std::string suffix = ".graph.json";
  for (const auto& entry : fs::directory_iterator(kRoot / kDir)) {
    const std::string file = entry.path().filename().string();
    if (file.size() > suffix.size() &&
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.push_back(file.substr(0, file.size() - suffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Loads and compiles the way `fxgraph plan FILE` does, naming the file by its relative path.
fx::Result<Plan> compileScenario(const std::string& name,
                                 AliasStrategy alias = AliasStrategy::viewClass) {
  const std::string rel = kDir + "/" + name + ".graph.json";
  fx::Result<Graph> graph = parseGraph(fx::test::readFile(kRoot / rel), rel);
  if (!graph) return graph.errors();
  CompileOptions options;
  options.alias = alias;
  return compile(graph.value(), options);
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += "  " + line + "\n";
  return out;
}

// Compares a compiled plan with the golden plan file `path`; a failed check shows the differences.
void matchesGolden(const Plan& plan, const fs::path& path) {
  fx::Result<fx::json::Document> golden =
      fx::json::Document::parse(fx::test::readFile(path), path.string());
  if (!golden.ok()) FAIL(fx::formatErrors(golden.errors()));
  const fx::json::Value& expected = golden->root().value();
  const fx::json::Value actual = planToJson(plan);
  if (expected == actual) return;
  std::vector<std::string> diff = diffPlanJson(expected, actual);
  if (diff.empty()) diff.push_back("(equal up to key order; regenerate the golden)");
  FAIL_CHECK("plan differs from " << path.filename() << " in " << diff.size()
                                  << " place(s); if intended, run tools/update-goldens.sh\n"
                                  << joined(diff));
}

}  // namespace

TEST_CASE("golden: every scenario matches its golden") {
  const std::vector<std::string> names = scenarios();
  CHECK(names.size() >= 30);
  int plans = 0, errors = 0, descriptorPlans = 0;
  for (const std::string& name : names) {
    CAPTURE(name);
    const fs::path plan = kRoot / kDir / (name + ".plan.json");
    const fs::path err = kRoot / kDir / (name + ".err");
    const bool isError = name.rfind("error_", 0) == 0;
    // Exactly one golden, of the kind the name promises.
    REQUIRE(fs::exists(isError ? err : plan));
    REQUIRE_FALSE(fs::exists(isError ? plan : err));
    if (isError) REQUIRE_FALSE(fs::exists(kRoot / kDir / (name + ".descriptor.plan.json")));

    fx::Result<Plan> result = compileScenario(name);
    if (isError) {
      ++errors;
      if (result.ok()) {
        FAIL_CHECK(name << " compiled, but " << err.filename() << " expects errors");
        continue;
      }
      const std::string expected = fx::test::readFile(err),
                        actual = fx::formatErrors(result.errors());
      if (actual != expected)
        FAIL_CHECK("errors differ from " << err.filename() << "\nexpected:\n"
                                         << expected << "actual:\n"
                                         << actual);
      continue;
    }

    ++plans;
    if (!result.ok()) {
      FAIL_CHECK(name << " failed to compile:\n" << fx::formatErrors(result.errors()));
      continue;
    }
    matchesGolden(result.value(), plan);
    const fs::path descriptor = kRoot / kDir / (name + ".descriptor.plan.json");
    if (fs::exists(descriptor)) {
      ++descriptorPlans;
      fx::Result<Plan> byDescriptor = compileScenario(name, AliasStrategy::descriptor);
      REQUIRE(byDescriptor.ok());
      matchesGolden(byDescriptor.value(), descriptor);
      // View classes never cost more than descriptors (docs/compiler.md, "View classes").
      CHECK(result.value().physicalBytes <= byDescriptor.value().physicalBytes);
    }
  }
  MESSAGE(plans << " plan goldens (" << descriptorPlans << " also by descriptor), " << errors
                << " error goldens");
  CHECK(descriptorPlans >= 3);
  CHECK(plans >= 30);
  CHECK(errors >= 15);
}

TEST_CASE("golden: the CLI agrees (fxgraph plan --check)") {
  const std::string cmd = "cd '" + kRoot.string() + "' && '" + FXGRAPH_CLI +
                          "' plan tests/golden/pass_kinds.graph.json --check "
                          "tests/golden/pass_kinds.plan.json > /dev/null";
  CHECK(std::system(cmd.c_str()) == 0);
  const std::string mismatch = "cd '" + kRoot.string() + "' && '" + FXGRAPH_CLI +
                               "' plan tests/golden/linear_chain.graph.json --check "
                               "tests/golden/long_chain.plan.json > /dev/null";
  CHECK(std::system(mismatch.c_str()) != 0);
}
