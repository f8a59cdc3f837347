// graph::readGraphFast, the loader's path without a json::Document: where it reads a file it must
// give exactly the Graph the Document reader gives, locations included, and it must leave every
// file with an error to that reader (which reports them). Checked on every graph file in the
// repository (the goldens, the example and the fuzzer's seeds, many of them broken on purpose)
// and on cases written for each rule.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/error_ids.h"
#include "engine/core/json_doc.h"
#include "engine/graph/graph_file.h"
#include "tests/graph/graph_compare.h"
#include "tests/test_files.h"

namespace fs = std::filesystem;
using namespace fx::graph;

namespace {

fx::Result<Graph> readThroughDocument(const std::string& text, const std::string& file) {
  auto doc = fx::json::Document::parse(text, file);
  if (!doc) return doc.errors();
  return graphFromDocument(doc.value());
}

// Whether the fast reader took `text`; when it did, its graph equals the Document reader's.
bool agrees(const std::string& text, const std::string& file) {
  const std::optional<Graph> fast = readGraphFast(text, file);
  if (!fast) return false;
  const auto slow = readThroughDocument(text, file);
  REQUIRE_MESSAGE(slow.ok(), file << ": the fast reader took a file with errors:\n"
                                  << fx::errorText(slow));
  CHECK_MESSAGE(test::graphDifference(*fast, slow.value()) == "",
                file << ": the readers differ in " << test::graphDifference(*fast, slow.value()));
  return true;
}

}  // namespace

TEST_CASE("the fast reader agrees with the Document reader on every graph file in the repository") {
  const fs::path root = FXGRAPH_SOURCE_DIR;
  int files = 0, taken = 0, valid = 0;
  for (const char* dir : {"tests/golden", "assets/graphs", "tests/fuzz/corpus/graph"}) {
    for (const auto& entry : fs::directory_iterator(root / dir)) {
      const std::string name = entry.path().filename().string();
      if (dir == std::string("tests/golden") && name.find(".graph.json") == std::string::npos)
        continue;
      const std::string text = fx::test::readFile(entry.path());
      ++files;
      valid += readThroughDocument(text, name).ok() ? 1 : 0;
      taken += agrees(text, name) ? 1 : 0;
    }
  }
  MESSAGE(files << " graph files, " << valid << " valid, " << taken << " read by the fast path");
  CHECK(files > 150);
  // Most valid files are of the shape the fast reader takes (the rest use "size" or errors).
  CHECK(taken * 2 > valid);
}

TEST_CASE("the fast reader takes the common constructs, in any key order") {
  // Passes before resources, an import that is also declared, a standard import, levels and a
  // valid level name, every pass key, whitespace and escapes.
  const std::string text = R"({
  "passes": [
    {"name": "a\u0062", "kind": "fullscreen", "effect": "fx", "reads": ["scene.color"],
     "writes": ["p.mip[1]"], "side_effect": true},
    {"name": "c", "reads": ["p.mip[1]", "scene.depth"], "modifies": ["scene.color"],
     "writes": ["output"]}
  ],
  "$schema": "../docs/schemas/graph.schema.json", "description": "d",
  "viewport": [320, 200],
  "imports": ["scene.color", "output"],
  "resources": {"p": {"format": "rgba16f", "levels": 3, "history": false},
                "scene.color": {"format": "rgba32f"}, "q": {"format": "r8", "layers": 2}},
  "outputs": ["output"]
})";
  REQUIRE(agrees(text, "f.graph.json"));
  const Graph g = *readGraphFast(text, "f.graph.json");
  CHECK(g.viewportWidth == 320);
  REQUIRE(g.resources.size() == 4);
  CHECK(g.resources[0].name == "scene.color");
  CHECK(g.resources[0].format == Format::rgba32f);
  CHECK(g.resources[0].imported);
  CHECK(g.resources[1].name == "output");
  CHECK(g.resources[1].loc.line == 10);
  CHECK(g.passes[0].name == "ab");
  CHECK(g.passes[0].loc.line == 3);
  CHECK(g.passes[0].loc.col == 5);
}

TEST_CASE(
    "the fast reader leaves errors and the constructs it does not read to the Document reader") {
  struct Case {
    const char* why;
    const char* text;
  };
  const Case cases[] = {
      {"not an object", R"([1])"},
      {"a lone scalar", R"("passes")"},
      {"a syntax error", R"({"passes": [], "outputs": []})"
                         "x"},
      {"no passes", R"({"outputs": []})"},
      {"no outputs", R"({"passes": []})"},
      {"an unknown key", R"({"passes": [], "outputs": [], "effects": []})"},
      {"a duplicate key", R"({"passes": [], "passes": [], "outputs": []})"},
      {"a duplicate pass key", R"({"passes": [{"name": "a", "name": "b"}], "outputs": []})"},
      {"a duplicate resource",
       R"({"resources": {"t": {"format": "r8"}, "t": {"format": "r8"}}, "passes": [], "outputs": []})"},
      {"a resource size", R"({"resources": {"t": {"format": "r8", "size": {"scale": 0.5}}},
                               "passes": [], "outputs": []})"},
      {"a resource without format", R"({"resources": {"t": {}}, "passes": [], "outputs": []})"},
      {"an unknown format",
       R"({"resources": {"t": {"format": "rgb9"}}, "passes": [], "outputs": []})"},
      {"an empty resource name",
       R"({"resources": {"": {"format": "r8"}}, "passes": [], "outputs": []})"},
      {"levels out of range",
       R"({"resources": {"t": {"format": "r8", "levels": 16}}, "passes": [], "outputs": []})"},
      {"levels as a float",
       R"({"resources": {"t": {"format": "r8", "levels": 2.0}}, "passes": [], "outputs": []})"},
      {"a pass without name", R"({"passes": [{"reads": []}], "outputs": []})"},
      {"an empty pass name", R"({"passes": [{"name": ""}], "outputs": []})"},
      {"an unknown kind", R"({"passes": [{"name": "a", "kind": "compute"}], "outputs": []})"},
      {"an unknown name", R"({"passes": [{"name": "a", "reads": ["nope"]}], "outputs": []})"},
      {"a bad level", R"({"resources": {"p": {"format": "r8", "levels": 2}},
                          "passes": [{"name": "a", "reads": ["p.mip[2]"]}], "outputs": []})"},
      {"a name that is not a string",
       R"({"passes": [{"name": "a", "reads": [1]}], "outputs": []})"},
      {"a duplicate import", R"({"imports": ["output", "output"], "passes": [], "outputs": []})"},
      {"an unknown import", R"({"imports": ["scene.albedo"], "passes": [], "outputs": []})"},
      {"a duplicate output", R"({"passes": [], "outputs": ["output", "output"]})"},
      {"a viewport of one number", R"({"viewport": [8], "passes": [], "outputs": []})"},
      {"a viewport of 0", R"({"viewport": [0, 8], "passes": [], "outputs": []})"},
      {"a $schema number", R"({"$schema": 1, "passes": [], "outputs": []})"},
      {"a NUL byte", "{\"passes\": [], \"outputs\": []}\0x"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.why);
    const std::string text =
        std::string(c.why) == "a NUL byte"
            ? std::string(c.text, sizeof("{\"passes\": [], \"outputs\": []}") + 1)
            : std::string(c.text);
    CHECK_FALSE(readGraphFast(text, "bad.graph.json"));
    // The public entry point still answers through the Document reader.
    const auto viaParse = parseGraph(text, "bad.graph.json");
    const auto viaDocument = readThroughDocument(text, "bad.graph.json");
    CHECK(viaParse.ok() == viaDocument.ok());
    CHECK(fx::errorText(viaParse) == fx::errorText(viaDocument));
  }
}
