// The raw graph file loader: what a good file loads into (errors: test_graph_file_errors.cpp).
#include <doctest/doctest.h>

#include <string>

#include "engine/graph/graph_file.h"
#include "engine/graph/plan.h"

using namespace fx::graph;

namespace {

Graph load(const std::string& text) {
  auto g = parseGraph(text, "g.json");
  REQUIRE_MESSAGE(g.ok(), fx::errorText(g));
  return g.value();
}

const ResourceDesc& res(const Graph& g, const std::string& name) {
  for (const ResourceDesc& r : g.resources)
    if (r.name == name) return r;
  FAIL("no resource " << name);
  return g.resources.front();
}

std::string lc(const fx::SourceLoc& loc) {
  return std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

}  // namespace

TEST_CASE("graph file: a complete file") {
  const Graph g = load(R"({
  "$schema": "../docs/schemas/graph.schema.json",
  "description": "everything once",
  "viewport": [1280, 720],
  "imports": ["scene.color", "custom.in", "scene.depth"],
  "resources": {
    "half": {"format": "rgba16f", "size": {"scale": 0.5}},
    "wide": {"format": "r8", "size": {"scale": [1, 0.25]}},
    "quarter": {"format": "rg16f", "size": {"scale": 0.5, "of": "half"}},
    "same": {"format": "rgba8", "size": {"of": "half"}},
    "lut": {"format": "rgba8", "size": {"width": 32, "height": 1024}},
    "full": {"format": "r11g11b10f"},
    "taa": {"format": "rgba16f", "history": true},
    "custom.in": {"format": "rgba32f", "size": {"width": 64, "height": 64}},
    "scene.depth": {"format": "depth24_stencil8"}
  },
  "passes": [
    {"name": "a", "kind": "scene", "writes": ["half"]},
    {"name": "b", "effect": "fx", "kind": "masked", "reads": ["half", "custom.in"], "writes": ["wide", "quarter"],
     "side_effect": true},
    {"name": "c", "writes": ["output"]}
  ],
  "outputs": ["output", "taa"]
})");
  CHECK(g.file == "g.json");
  CHECK(g.viewportWidth == 1280);
  CHECK(g.viewportHeight == 720);

  // Imports first, in the file's order, then the other declared resources in theirs.
  std::vector<std::string> names;
  for (const ResourceDesc& r : g.resources) names.push_back(r.name);
  CHECK(names == std::vector<std::string>{"scene.color", "custom.in", "scene.depth", "half", "wide",
                                          "quarter", "same", "lut", "full", "taa"});

  const ResourceDesc& color = res(g, "scene.color");
  CHECK(color.imported);
  CHECK(color.format == Format::rgba16f);
  CHECK(lc(color.loc) == "5:15");  // the import's entry
  const ResourceDesc& custom = res(g, "custom.in");
  CHECK(custom.imported);
  CHECK(custom.format == Format::rgba32f);
  CHECK(custom.size.mode == SizeSpec::Mode::absolute);
  CHECK(lc(custom.loc) == "14:5");                    // its declaration's key
  const ResourceDesc& depth = res(g, "scene.depth");  // declaration overrides the default
  CHECK(depth.imported);
  CHECK(depth.format == Format::depth24_stencil8);

  const ResourceDesc& half = res(g, "half");
  CHECK_FALSE(half.imported);
  CHECK(half.size.mode == SizeSpec::Mode::viewport);
  CHECK(half.size.scaleX == 0.5);
  CHECK(half.size.scaleY == 0.5);
  CHECK(half.loc.file == "g.json");
  CHECK(lc(half.loc) == "7:5");
  const ResourceDesc& wide = res(g, "wide");
  CHECK(wide.format == Format::r8);
  CHECK(wide.size.scaleX == 1.0);
  CHECK(wide.size.scaleY == 0.25);
  const ResourceDesc& quarter = res(g, "quarter");
  CHECK(quarter.size.mode == SizeSpec::Mode::relative);
  CHECK(quarter.size.relativeTo == "half");
  CHECK(quarter.size.scaleX == 0.5);
  const ResourceDesc& same = res(g, "same");
  CHECK(same.size.mode == SizeSpec::Mode::relative);
  CHECK(same.size.scaleX == 1.0);
  CHECK(same.size.scaleY == 1.0);
  const ResourceDesc& lut = res(g, "lut");
  CHECK(lut.size.mode == SizeSpec::Mode::absolute);
  CHECK(lut.size.width == 32);
  CHECK(lut.size.height == 1024);
  const ResourceDesc& full = res(g, "full");
  CHECK(full.size.mode == SizeSpec::Mode::viewport);
  CHECK(full.size.scaleX == 1.0);
  CHECK_FALSE(full.history);
  CHECK(res(g, "taa").history);

  REQUIRE(g.passes.size() == 3);
  CHECK(g.passes[0].name == "a");
  CHECK(g.passes[0].kind == PassKind::scene);
  CHECK(g.passes[0].effect.empty());
  CHECK(g.passes[0].reads.empty());
  CHECK(lc(g.passes[0].loc) == "18:5");
  CHECK(g.passes[1].kind == PassKind::masked);
  CHECK(g.passes[1].effect == "fx");
  CHECK(g.passes[1].reads == std::vector<std::string>{"half", "custom.in"});
  CHECK(g.passes[1].writes == std::vector<std::string>{"wide", "quarter"});
  CHECK(g.passes[1].sideEffect);
  CHECK(g.passes[2].kind == PassKind::fullscreen);  // the default
  CHECK_FALSE(g.passes[2].sideEffect);
  CHECK(g.outputs == std::vector<std::string>{"output", "taa"});
}

TEST_CASE("graph file: the smallest file, and standard imports used without listing them") {
  const Graph g =
      load(R"({"passes": [{"name": "p", "reads": ["scene.color"], "writes": ["output"]}],
                           "outputs": ["output"]})");
  CHECK(g.resources.empty());  // compile() adds the standard imports a graph uses
  CHECK(g.viewportWidth == 1920);
  CHECK(g.viewportHeight == 1080);
  auto plan = compile(g);
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  CHECK(plan->findResource("scene.color") >= 0);
  CHECK(plan->resources[size_t(plan->findResource("scene.color"))].imported);
}

TEST_CASE("graph file: the example asset loads and compiles, with a culled branch") {
  auto plan = compileGraphFile(FXGRAPH_SOURCE_DIR "/assets/graphs/example.graph.json");
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  CHECK(plan->width == 1920);
  bool anyCulled = false;
  for (const PlanPass& p : plan->passes) anyCulled = anyCulled || p.culled;
  CHECK(anyCulled);
  CHECK(plan->physicalBytes < plan->unaliasedBytes);
}

TEST_CASE("graph file: compile errors point into the file") {
  // Loading succeeds; the compiler's own checks (here: two writers) use the locations the loader
  // recorded.
  const Graph g = load(R"({"resources": {"a": {"format": "rgba8"}},
  "passes": [
    {"name": "p", "writes": ["a"]},
    {"name": "q", "writes": ["a"]}
  ],
  "outputs": ["a"]})");
  auto plan = compile(g);
  REQUIRE_FALSE(plan.ok());
  CHECK(plan.error().loc.file == "g.json");
  CHECK(plan.error().loc.line == 4);
  CHECK(plan.error().loc.col == 5);
}

TEST_CASE("graph file: the documented example loads and compiles as described") {
  auto doc = fx::json::readTextFile(FXGRAPH_SOURCE_DIR "/docs/graph-format.md");
  REQUIRE(doc.ok());
  const std::string& md = doc.value();
  const size_t section = md.find("## A complete example");
  REQUIRE(section != std::string::npos);
  const size_t start = md.find("```json\n", section) + 8;
  const size_t end = md.find("```", start);
  auto plan = compile(load(md.substr(start, end - start)));
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  CHECK(plan->passes[size_t(plan->findPass("debug/depth"))].culled);
  CHECK_FALSE(plan->passes[size_t(plan->findPass("readback"))].culled);
  CHECK(plan->sceneBuffers == std::vector<std::string>{"scene.color"});
  CHECK(plan->resources[size_t(plan->findResource("taa/history"))].history);
}

TEST_CASE("graph file: the JSON Schema lists the same formats, kinds and keys as the loader") {
  auto schema = fx::json::Document::load(FXGRAPH_SOURCE_DIR "/docs/schemas/graph.schema.json");
  REQUIRE_MESSAGE(schema.ok(), fx::errorText(schema));
  const fx::json::Value& s = schema->root().value();
  const std::vector<std::string> formats(allFormatNames().begin(), allFormatNames().end());
  CHECK(s["$defs"]["format"]["enum"].get<std::vector<std::string>>() == formats);
  std::vector<std::string> kinds;
  for (PassKind k : {PassKind::scene, PassKind::mask, PassKind::fullscreen, PassKind::masked})
    kinds.emplace_back(passKindName(k));
  CHECK(s["$defs"]["pass"]["properties"]["kind"]["enum"].get<std::vector<std::string>>() == kinds);

  // Every key the schema allows loads; one the schema forbids does not.
  CHECK(parseGraph(R"({"$schema": "x", "description": "d", "viewport": [8, 8], "resources": {},
                       "imports": [], "passes": [], "outputs": []})",
                   "g.json")
            .ok());
  std::vector<std::string> top;
  for (auto it = s["properties"].begin(); it != s["properties"].end(); ++it)
    top.push_back(it.key());
  CHECK(top == std::vector<std::string>{"$schema", "description", "viewport", "resources",
                                        "imports", "passes", "outputs"});
  std::vector<std::string> passKeys;
  for (auto it = s["$defs"]["pass"]["properties"].begin();
       it != s["$defs"]["pass"]["properties"].end(); ++it)
    passKeys.push_back(it.key());
  CHECK(passKeys == std::vector<std::string>{"name", "kind", "effect", "reads", "writes",
                                             "modifies", "side_effect"});
}
