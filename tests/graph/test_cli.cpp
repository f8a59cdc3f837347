// The real `fxgraph` binary: exit codes 0/1/2, --help and --version, output formats, --check.
#include <doctest/doctest.h>

#ifdef FXGRAPH_CLI

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/core/json_doc.h"
#include "tests/cli_runner.h"

namespace fs = std::filesystem;

namespace {

const std::string kExample = FXGRAPH_SOURCE_DIR "/assets/graphs/example.graph.json";

using fx::test::CliRun;
using fx::test::contains;
using fx::test::fxgraph;

const fs::path& scratch() { return fx::test::scratchDir(); }
std::string write(const std::string& name, const std::string& text) {
  return fx::test::writeScratch(name, text);
}

}  // namespace

TEST_CASE("cli: --version and --help") {
  CliRun r = fxgraph("--version");
  CHECK(r.code == 0);
  CHECK(r.out == "fxgraph 0.1.0\n");
  r = fxgraph("--help");
  CHECK(r.code == 0);
  CHECK(contains(r.out, "plan"));
  CHECK(contains(r.out, "Exit codes"));
  r = fxgraph("plan --help");
  CHECK(r.code == 0);
  CHECK(contains(r.out, "--size WxH"));
  CHECK(contains(r.out, "--check"));
  CHECK(contains(r.out, "--json"));
  CHECK(contains(r.out, "--dot"));
}

TEST_CASE("cli: wrong usage exits 2") {
  CHECK(fxgraph("").code == 2);
  CHECK(fxgraph("frobnicate").code == 2);
  CHECK(fxgraph("plan").code == 2);
  CHECK(fxgraph("plan " + kExample + " --json --dot").code == 2);
  CHECK(fxgraph("plan " + kExample + " --json --check x.json").code == 2);
  CHECK(fxgraph("plan " + kExample + " --bogus").code == 2);
  for (const char* size : {"0x0", "abc", "10x", "x10", "20000x10", "10x-5", "1.5x2", "64"}) {
    CAPTURE(size);
    const CliRun r = fxgraph("plan " + kExample + " --size " + size);
    CHECK(r.code == 2);
    CHECK(contains(r.err, "--size: expected WxH with each side from 1 to 16384, got '" +
                              std::string(size) + "'"));
    CHECK(r.out.empty());
  }
}

TEST_CASE("cli: plan prints a table, JSON or DOT") {
  CliRun r = fxgraph("plan " + kExample);
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.rfind("plan 1920x1080: ", 0) == 0);
  CHECK(contains(r.out, "culled"));
  CHECK(contains(r.out, "memory: "));

  r = fxgraph("plan " + kExample + " --size 640x360 --json");
  CHECK(r.code == 0);
  auto doc = fx::json::Document::parse(r.out, "stdout");
  REQUIRE_MESSAGE(doc.ok(), fx::errorText(doc));
  CHECK(doc->root().value()["size"] == fx::json::Value::parse("[640, 360]"));
  CHECK(doc->root().value()["passes"].size() > 3);

  r = fxgraph("plan " + kExample + " --size 640X360 --dot");
  CHECK(r.code == 0);
  CHECK(r.out.rfind("digraph plan {", 0) == 0);
  CHECK(contains(r.out, "label=\"plan 640x360, aliasing by view-class\""));
}

TEST_CASE("cli: --alias picks the aliasing strategy") {
  const std::string chain = FXGRAPH_SOURCE_DIR "/tests/golden/view_class_chain";
  CliRun r = fxgraph("plan " + chain + ".graph.json --alias descriptor --check " + chain +
                     ".descriptor.plan.json");
  CHECK(r.code == 0);
  r = fxgraph("plan " + chain + ".graph.json --alias view-class --check " + chain + ".plan.json");
  CHECK(r.code == 0);
  // The default is view-class, which the descriptor golden does not match.
  r = fxgraph("plan " + chain + ".graph.json --check " + chain + ".descriptor.plan.json");
  CHECK(r.code == 1);
  CHECK(contains(r.out, "alias: expected \"descriptor\", got \"view-class\""));
  r = fxgraph("plan " + chain + ".graph.json --alias format");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "--alias: expected descriptor or view-class, got 'format'"));
}

TEST_CASE("cli: bad input exits 1 with file:line:col errors") {
  CliRun r = fxgraph("plan " + (scratch() / "missing.graph.json").string());
  CHECK(r.code == 1);
  CHECK(r.err == (scratch() / "missing.graph.json").string() +
                     ": error: cannot open file: No such file or directory\n");

  const std::string bad = write("bad.graph.json",
                                "{\n  \"passes\": [\n    {\"name\": \"a\", \"raeds\": []}\n  ],\n  "
                                "\"outputs\": [\"output\",]\n}\n");
  r = fxgraph("plan " + bad);
  CHECK(r.code == 1);
  CHECK(r.out.empty());
  CHECK(r.err == bad +
                     ":5:24: error: unexpected ']'; expected a value (JSON does not allow a "
                     "trailing comma)\n");

  const std::string unknown =
      write("unknown.graph.json",
            "{\n  \"passes\": [\n    {\"name\": \"a\", \"raeds\": [], \"writes\": [\"output\"]}\n  "
            "],\n  \"outputs\": [\"output\"]\n}\n");
  r = fxgraph("plan " + unknown);
  CHECK(r.code == 1);
  CHECK(r.err ==
        unknown + ":3:19: error: unknown key 'raeds' in pass 'a'; did you mean 'reads'?\n");

  // Errors found by the compiler carry the loader's locations too.
  const std::string cycle = write("cycle.graph.json", R"({
  "resources": {"a": {"format": "rgba8"}, "b": {"format": "rgba8"}},
  "passes": [
    {"name": "p", "reads": ["b"], "writes": ["a"]},
    {"name": "q", "reads": ["a"], "writes": ["b"]}
  ],
  "outputs": ["b"]
})");
  r = fxgraph("plan " + cycle);
  CHECK(r.code == 1);
  CHECK(r.err.rfind(cycle + ":4:5: error: ", 0) == 0);
  CHECK(r.out.empty());
}

TEST_CASE("cli: chain files are recognised by content and planned through the chain loader") {
  const std::string chain = write("c.json", "{\"effects\": [\n  {\"effect\": \"blomm\"}]}");
  CliRun r = fxgraph("plan " + chain);
  CHECK(r.code == 1);
  CHECK(r.err.rfind(chain + ":2:14: error: unknown effect 'blomm'", 0) == 0);
  r = fxgraph("plan " + write("ok.chain.json", R"({"effects": [{"effect": "bloom"}]})"));
  CHECK(r.code == 0);
  CHECK(r.out.rfind("plan 1920x1080: ", 0) == 0);
}

TEST_CASE("cli: --check against a golden plan") {
  const CliRun json = fxgraph("plan " + kExample + " --json");
  REQUIRE(json.code == 0);
  const std::string golden = write("example.plan.json", json.out);

  CliRun r = fxgraph("plan " + kExample + " --check " + golden);
  CHECK(r.code == 0);
  CHECK(r.out == kExample + ": plan matches " + golden + "\n");
  CHECK(r.err.empty());

  r = fxgraph("plan " + kExample + " --size 1280x720 --check " + golden);
  CHECK(r.code == 1);
  CHECK(r.out.rfind(kExample + ": plan differs from " + golden + " in ", 0) == 0);
  CHECK(contains(r.out, "\n  size: expected [1920,1080], got [1280,720]\n"));
  CHECK(contains(r.out, "\n  memory.physical_bytes: expected "));

  std::string edited = json.out;
  const std::string from = "\"culled\": true", to = "\"culled\": false";
  REQUIRE(contains(edited, from));
  edited.replace(edited.find(from), from.size(), to);
  r = fxgraph("plan " + kExample + " --check " + write("edited.plan.json", edited));
  CHECK(r.code == 1);
  CHECK(contains(r.out,
                 "in 1 place:\n  passes[10] \"debug/depth\": culled: expected false, got true\n"));

  r = fxgraph("plan " + kExample + " --check " +
              write("broken.plan.json", "{\"size\": [1, 2]\n\"passes\": []}"));
  CHECK(r.code == 1);
  CHECK(contains(r.err, "broken.plan.json:2:1: error: unexpected string; expected '}'"));

  r = fxgraph("plan " + kExample + " --check " + (scratch() / "none.json").string());
  CHECK(r.code == 1);
  CHECK(contains(r.err, "none.json: error: cannot open file"));
}

TEST_CASE("cli: plan --why explains a pass or resource, and rejects an unknown name") {
  CliRun r = fxgraph("plan " + kExample + " --why debug/depth");
  CHECK(r.code == 0);
  CHECK(contains(r.out, "pass 'debug/depth' (#10) is culled: nothing that reaches an output"));
  CHECK(contains(r.out, "resource 'debug/depth' (r16f 480x270) is culled"));
  r = fxgraph("plan " + kExample + " --why debug/dept");
  CHECK(r.code == 1);
  CHECK(contains(r.err, "did you mean 'debug/depth'?"));
  CHECK(fxgraph("plan " + kExample + " --why x --json").code == 2);
}

#endif  // FXGRAPH_CLI
