// The raw graph file loader's errors: each with its exact message and file:line:col.
#include <doctest/doctest.h>

#include <string>

#include "engine/graph/graph_file.h"

using namespace fx::graph;

namespace {

// All errors of a bad file, one per line.
std::string errors(const std::string& text) {
  auto g = parseGraph(text, "g.json");
  REQUIRE_MESSAGE(!g.ok(), "expected errors");
  return fx::formatErrors(g.errors());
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
  CHECK(errors("[]") == "g.json:1:1: error: expected a graph object, got an array\n");
  CHECK(errors("{}") ==
        "g.json:1:1: error: graph is missing required key 'passes'\n"
        "g.json:1:1: error: graph is missing required key 'outputs'\n");
  CHECK(errors(R"({"passes": [], "outputs": [],
  "pases": 1, "colour": 2})") ==
        "g.json:2:3: error: unknown key 'pases' in graph; did you mean 'passes'?\n"
        "g.json:2:15: error: unknown key 'colour' in graph; expected one of '$schema', "
        "'description', 'viewport', 'resources', 'imports', 'passes', 'outputs'\n");
  CHECK(errors(R"({"passes": {}, "outputs": "output", "description": 5})") ==
        "g.json:1:12: error: expected an array for 'passes', got an object\n"
        "g.json:1:27: error: expected an array of resource names for 'outputs', got a string "
        "(\"output\")\n"
        "g.json:1:52: error: expected a string for 'description', got a number (5)\n");
}

TEST_CASE("graph file: viewport") {
  const std::string head = "{\"passes\": [], \"outputs\": [],\n \"viewport\": ";
  CHECK(errors(head + "1920}") ==
        "g.json:2:14: error: expected [width, height] for 'viewport', got a number (1920)\n");
  CHECK(errors(head + "[1920]}") ==
        "g.json:2:14: error: expected [width, height] for 'viewport', got an array\n");
  CHECK(errors(head + "[0, 20000]}") ==
        "g.json:2:15: error: 'viewport[0]' must be between 1 and 16384, got 0\n"
        "g.json:2:18: error: 'viewport[1]' must be between 1 and 16384, got 20000\n");
  CHECK(errors(head + "[64.5, 64]}") ==
        "g.json:2:15: error: expected an integer for 'viewport[0]', got a number (64.5)\n");
}

TEST_CASE("graph file: resources") {
  CHECK(errors(R"({"passes": [], "outputs": [], "resources": []})") ==
        "g.json:1:44: error: expected an object for 'resources', got an array\n");
  CHECK(
      errors(R"({"passes": [], "outputs": [], "resources": {
  "a": "rgba8",
  "": {"format": "rgba8"},
  "b": {},
  "c": {"format": "rgba16", "history": "yes"},
  "d": {"format": "bgra", "fromat": 1},
  "e": {"format": 3}
}})") ==
      "g.json:2:8: error: expected a resource descriptor object for 'a', got a string (\"rgba8\")\n"
      "g.json:3:3: error: resource name must not be empty\n"
      "g.json:4:8: error: resource 'b' is missing required key 'format'\n"
      "g.json:5:19: error: unknown format 'rgba16'; did you mean 'rgba16f'?\n"
      "g.json:5:40: error: expected a boolean for 'history', got a string (\"yes\")\n"
      "g.json:6:19: error: unknown format 'bgra'; expected one of 'rgba8', 'srgb8_alpha8', "
      "'rgba16f', 'rgba32f', 'r8', 'rg8', 'r16f', 'rg16f', 'r32f', 'rg32f', 'r11g11b10f', "
      "'rgb10a2', 'depth32f', 'depth24_stencil8', 'stencil8'\n"
      "g.json:6:27: error: unknown key 'fromat' in resource 'd'; did you mean 'format'?\n"
      "g.json:7:19: error: expected a string for 'format', got a number (3)\n");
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
  CHECK(errors(R"({"passes": [], "outputs": [], "imports": "scene.color"})") ==
        "g.json:1:42: error: expected an array of resource names for 'imports', got a string "
        "(\"scene.color\")\n");
  CHECK(errors(R"({"passes": [], "outputs": [],
  "imports": ["scene.color", 4, "scene.color", "scene.colour", "mine"]})") ==
        "g.json:2:30: error: expected a string for 'imports[1]', got a number (4)\n"
        "g.json:2:33: error: duplicate import 'scene.color'\n"
        "g.json:2:48: error: import 'scene.colour' is neither a standard import (scene.color, "
        "scene.depth, scene.velocity, scene.normal, output) nor declared in 'resources'; did you "
        "mean 'scene.color'?\n"
        "g.json:2:64: error: import 'mine' is neither a standard import (scene.color, "
        "scene.depth, scene.velocity, scene.normal, output) nor declared in 'resources'\n");
}

TEST_CASE("graph file: passes") {
  CHECK(errors(R"({"outputs": [], "resources": {"bright": {"format": "rgba8"}}, "passes": [
  "blur",
  {"kind": "scene"},
  {"name": ""},
  {"name": 7},
  {"name": "a", "raeds": [], "kind": "fulscreen", "effect": 1, "side_effect": "no"},
  {"name": "b", "reads": "bright", "writes": [1]},
  {"name": "c", "reads": ["brigth", "scene.color", "scene.depht"], "writes": ["nothing"]}
]})") == "g.json:2:3: error: expected a pass object for 'passes[0]', got a string (\"blur\")\n"
         "g.json:3:3: error: pass is missing required key 'name'\n"
         "g.json:4:12: error: pass name must not be empty\n"
         "g.json:5:12: error: expected a string for 'name', got a number (7)\n"
         "g.json:6:17: error: unknown key 'raeds' in pass 'a'; did you mean 'reads'?\n"
         "g.json:6:38: error: unknown pass kind 'fulscreen'; did you mean 'fullscreen'?\n"
         "g.json:6:61: error: expected a string for 'effect', got a number (1)\n"
         "g.json:6:79: error: expected a boolean for 'side_effect', got a string (\"no\")\n"
         "g.json:7:26: error: expected an array of resource names for 'reads', got a string "
         "(\"bright\")\n"
         "g.json:7:47: error: expected a string for 'writes[0]', got a number (1)\n"
         "g.json:8:27: error: pass 'c' reads unknown resource 'brigth'; did you mean 'bright'?\n"
         "g.json:8:52: error: pass 'c' reads unknown resource 'scene.depht'; did you mean "
         "'scene.depth'?\n"
         "g.json:8:79: error: pass 'c' writes unknown resource 'nothing'\n");
}

TEST_CASE("graph file: outputs") {
  CHECK(errors(R"({"passes": [], "resources": {"final": {"format": "rgba8"}},
  "outputs": ["final", "output", "final", "fnal", 2]})") ==
        "g.json:2:34: error: duplicate output 'final'\n"
        "g.json:2:43: error: 'outputs' names unknown resource 'fnal'; did you mean 'final'?\n"
        "g.json:2:51: error: expected a string for 'outputs[4]', got a number (2)\n");
}

TEST_CASE("graph file: a bad descriptor causes no follow-up errors where its name is used") {
  CHECK(errors(R"({"resources": {"a": {"format": "nope"}},
  "passes": [{"name": "p", "writes": ["a"]}], "outputs": ["a"]})") ==
        "g.json:1:32: error: unknown format 'nope'; expected one of 'rgba8', 'srgb8_alpha8', "
        "'rgba16f', 'rgba32f', 'r8', 'rg8', 'r16f', 'rg16f', 'r32f', 'rg32f', 'r11g11b10f', "
        "'rgb10a2', 'depth32f', 'depth24_stencil8', 'stencil8'\n");
}
