// The raw graph file loader's errors: each with its catalogue id and file:line:col, and with the
// exact message for files, JSON syntax and sizes (the size reader is shared with effect files).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "engine/graph/graph_file.h"
#include "tests/error_id_lists.h"

using namespace fx::graph;

namespace {

using Lines = std::vector<std::string>;

// All errors of a bad file, one per line.
std::string errors(const std::string& text) {
  auto g = parseGraph(text, "g.json");
  REQUIRE_MESSAGE(!g.ok(), "expected errors");
  return fx::formatErrors(g.errors());
}

// The same errors as "file:line:col: id".
Lines ids(const std::string& text) {
  auto g = parseGraph(text, "g.json");
  REQUIRE_MESSAGE(!g.ok(), "expected errors");
  return fx::test::errorIds(g);
}

}  // namespace

TEST_CASE("graph file: missing files and JSON errors") {
  auto missing = loadGraphFile("/no/such/file.graph.json");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().str() ==
        "/no/such/file.graph.json: error: cannot open file: No such file or directory");
  CHECK(errors("{\"passes\": [],\n \"outputs\": [}") ==
        "g.json:2:14: error: unexpected '}'; expected a value\n");
  CHECK(errors("{\"passes\": [], \"outputs\": [], \"passes\": []}") ==
        "g.json:1:31: error: duplicate key 'passes' (first defined at line 1, column 2)\n");
}

TEST_CASE("graph file: top level") {
  CHECK(ids("[]") == Lines{"g.json:1:1: json_type"});
  CHECK(ids("{}") == Lines{"g.json:1:1: json_missing_key", "g.json:1:1: json_missing_key"});
  CHECK(ids(R"({"passes": [], "outputs": [],
  "pases": 1, "colour": 2})") ==
        Lines{"g.json:2:3: json_unknown_key", "g.json:2:15: json_unknown_key"});
  CHECK(ids(R"({"passes": {}, "outputs": "output", "description": 5})") ==
        Lines{"g.json:1:12: json_type", "g.json:1:27: json_type", "g.json:1:52: json_type"});
}

TEST_CASE("graph file: viewport") {
  const std::string head = "{\"passes\": [], \"outputs\": [],\n \"viewport\": ";
  CHECK(ids(head + "1920}") == Lines{"g.json:2:14: json_type"});
  CHECK(ids(head + "[1920]}") == Lines{"g.json:2:14: json_type"});
  CHECK(ids(head + "[0, 20000]}") ==
        Lines{"g.json:2:15: json_out_of_range", "g.json:2:18: json_out_of_range"});
  CHECK(ids(head + "[64.5, 64]}") == Lines{"g.json:2:15: json_type"});
}

TEST_CASE("graph file: resources") {
  CHECK(ids(R"({"passes": [], "outputs": [], "resources": []})") ==
        Lines{"g.json:1:44: json_type"});
  CHECK(ids(R"({"passes": [], "outputs": [], "resources": {
  "a": "rgba8",
  "": {"format": "rgba8"},
  "b": {},
  "c": {"format": "rgba16", "history": "yes"},
  "d": {"format": "bgra", "fromat": 1},
  "e": {"format": 3}
}})") == Lines{"g.json:2:8: json_type", "g.json:3:3: graph_empty_name",
               "g.json:4:8: json_missing_key", "g.json:5:19: json_unknown_choice",
               "g.json:5:40: json_type", "g.json:6:19: json_unknown_choice",
               "g.json:6:27: json_unknown_key", "g.json:7:19: json_type"});
}

TEST_CASE("graph file: sizes") {
  CHECK(
      errors(R"({"passes": [], "outputs": [], "resources": {
  "a": {"format": "r8", "size": 0.5},
  "b": {"format": "r8", "size": {}},
  "c": {"format": "r8", "size": {"scale": 0.5, "width": 4, "height": 4}},
  "d": {"format": "r8", "size": {"width": 4}},
  "e": {"format": "r8", "size": {"width": 0, "height": 16385}},
  "f": {"format": "r8", "size": {"scale": 0}},
  "g": {"format": "r8", "size": {"scale": [1, 2, 3]}},
  "h": {"format": "r8", "size": {"scale": [0.5, -1]}},
  "i": {"format": "r8", "size": {"scale": "half"}},
  "j": {"format": "r8", "size": {"of": 7}},
  "k": {"format": "r8", "size": {"of": "aa"}},
  "l": {"format": "r8", "size": {"scael": 1}}
}})") ==
      "g.json:2:33: error: expected an object ({\"scale\": s}, {\"scale\": s, \"of\": name} or "
      "{\"width\": w, \"height\": h}) for 'size', got a number (0.5)\n"
      "g.json:3:33: error: size of resource 'b' needs 'scale' (with an optional 'of') or 'width' "
      "and 'height'\n"
      "g.json:4:33: error: size of resource 'c' mixes 'scale'/'of' with 'width'/'height'; use "
      "one or the other\n"
      "g.json:5:33: error: size of resource 'd' is missing required key 'height'\n"
      "g.json:6:43: error: 'width' must be between 1 and 16384, got 0\n"
      "g.json:6:56: error: 'height' must be between 1 and 16384, got 16385\n"
      "g.json:7:43: error: 'scale' must be greater than 0, got 0\n"
      "g.json:8:43: error: expected [sx, sy] for 'scale', got an array of 3 values\n"
      "g.json:9:49: error: 'scale[1]' must be greater than 0, got -1\n"
      "g.json:10:43: error: expected a number or [sx, sy] for 'scale', got a string (\"half\")\n"
      "g.json:11:40: error: expected a string for 'of', got a number (7)\n"
      "g.json:12:40: error: size of resource 'k' is relative to unknown resource 'aa'; did you "
      "mean 'a'?\n"
      "g.json:13:34: error: unknown key 'scael' in size of resource 'l'; did you mean 'scale'?\n");
}

TEST_CASE("graph file: imports") {
  CHECK(ids(R"({"passes": [], "outputs": [], "imports": "scene.color"})") ==
        Lines{"g.json:1:42: json_type"});
  CHECK(ids(R"({"passes": [], "outputs": [],
  "imports": ["scene.color", 4, "scene.color", "scene.colour", "mine"]})") ==
        Lines{"g.json:2:30: json_type", "g.json:2:33: graph_duplicate_import",
              "g.json:2:48: graph_unknown_import", "g.json:2:64: graph_unknown_import"});
}

TEST_CASE("graph file: passes") {
  CHECK(ids(R"({"outputs": [], "resources": {"bright": {"format": "rgba8"}}, "passes": [
  "blur",
  {"kind": "scene"},
  {"name": ""},
  {"name": 7},
  {"name": "a", "raeds": [], "kind": "fulscreen", "effect": 1, "side_effect": "no"},
  {"name": "b", "reads": "bright", "writes": [1]},
  {"name": "c", "reads": ["brigth", "scene.color", "scene.depht"], "writes": ["nothing"]}
]})") == Lines{"g.json:2:3: json_type", "g.json:3:3: json_missing_key",
               "g.json:4:12: graph_empty_name", "g.json:5:12: json_type",
               "g.json:6:17: json_unknown_key", "g.json:6:38: json_unknown_choice",
               "g.json:6:61: json_type", "g.json:6:79: json_type", "g.json:7:26: json_type",
               "g.json:7:47: json_type", "g.json:8:27: graph_unknown_resource",
               "g.json:8:52: graph_unknown_resource", "g.json:8:79: graph_unknown_resource"});
}

TEST_CASE("graph file: outputs") {
  CHECK(ids(R"({"passes": [], "resources": {"final": {"format": "rgba8"}},
  "outputs": ["final", "output", "final", "fnal", 2]})") ==
        Lines{"g.json:2:34: graph_duplicate_output", "g.json:2:43: graph_unknown_resource",
              "g.json:2:51: json_type"});
}

TEST_CASE("graph file: a bad descriptor causes no follow-up errors where its name is used") {
  CHECK(ids(R"({"resources": {"a": {"format": "nope"}},
  "passes": [{"name": "p", "writes": ["a"]}], "outputs": ["a"]})") ==
        Lines{"g.json:1:32: json_unknown_choice"});
}
