// Plan writers (JSON, DOT, text) on plans built by hand.
#include <doctest/doctest.h>

#include <string>

#include "engine/core/json_doc.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_diff.h"
#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "tests/graph/plan_samples.h"

using namespace fx::graph;
using fx::json::Value;

using fx::graph::test::planPass;
using fx::graph::test::samplePlan;

TEST_CASE("plan json: keys, order and names") {
  CHECK(planToJsonText(samplePlan()) == R"({
  "size": [64, 32],
  "alias": "view-class",
  "passes": [
    {
      "name": "bright",
      "effect": "bloom",
      "kind": "fullscreen",
      "reads": ["scene.color"],
      "writes": ["half"],
      "culled": false,
      "side_effect": false
    },
    {
      "name": "taa",
      "effect": "taa",
      "kind": "fullscreen",
      "reads": ["half", "taa"],
      "writes": ["taa", "output"],
      "culled": false,
      "side_effect": false
    },
    {
      "name": "debug",
      "effect": "",
      "kind": "fullscreen",
      "reads": ["scene.color"],
      "writes": ["dead \"x\""],
      "culled": true,
      "side_effect": false
    },
    {
      "name": "readback",
      "effect": "",
      "kind": "fullscreen",
      "reads": ["output"],
      "writes": [],
      "culled": false,
      "side_effect": true
    }
  ],
  "resources": [
    {
      "name": "scene.color",
      "format": "rgba16f",
      "width": 64,
      "height": 32,
      "first": 0,
      "last": 2,
      "history": false,
      "imported": true,
      "culled": false
    },
    {
      "name": "half",
      "format": "rgba16f",
      "width": 32,
      "height": 16,
      "physical": 0,
      "first": 0,
      "last": 1,
      "history": false,
      "imported": false,
      "culled": false
    },
    {
      "name": "taa",
      "format": "rgba16f",
      "width": 64,
      "height": 32,
      "physical": 1,
      "first": 1,
      "last": 1,
      "history": true,
      "imported": false,
      "culled": false
    },
    {
      "name": "output",
      "format": "rgba8",
      "width": 64,
      "height": 32,
      "first": 1,
      "last": 3,
      "history": false,
      "imported": true,
      "culled": false
    },
    {
      "name": "dead \"x\"",
      "format": "r8",
      "width": 64,
      "height": 32,
      "first": -1,
      "last": -1,
      "history": false,
      "imported": false,
      "culled": true
    }
  ],
  "physical": [
    {
      "id": 0,
      "format": "rgba16f",
      "width": 32,
      "height": 16,
      "bytes": 4096,
      "history": false,
      "resources": ["half"]
    },
    {
      "id": 1,
      "format": "rgba16f",
      "width": 64,
      "height": 32,
      "bytes": 32768,
      "history": true,
      "resources": ["taa"]
    }
  ],
  "memory": {
    "physical_bytes": 36864,
    "unaliased_bytes": 45056,
    "peak_live_bytes": 36864
  },
  "scene_buffers": ["scene.color"]
}
)");
}

TEST_CASE("plan json: an empty plan and bad indices") {
  CHECK(planToJsonText(Plan{}) == R"({
  "size": [0, 0],
  "alias": "view-class",
  "passes": [],
  "resources": [],
  "physical": [],
  "memory": {
    "physical_bytes": 0,
    "unaliased_bytes": 0,
    "peak_live_bytes": 0
  },
  "scene_buffers": []
}
)");
  Plan broken;
  broken.passes.push_back(planPass("p", "", {7}, {}));
  CHECK(planToJson(broken)["passes"][0]["reads"][0] == "<bad resource 7>");
}

TEST_CASE("plan json: text parses back to the same value") {
  const Value original = planToJson(samplePlan());
  auto doc = fx::json::Document::parse(planToJsonText(samplePlan()), "golden.json");
  REQUIRE(doc.ok());
  CHECK(diffPlanJson(doc->root().value(), original).empty());
  CHECK(doc->root().value() == original);
}

TEST_CASE("plan dot: passes, resources, physical ids, culled and history") {
  const std::string dot = planToDot(samplePlan());
  CHECK(dot.rfind("digraph plan {\n", 0) == 0);
  CHECK(dot.substr(dot.size() - 2) == "}\n");
  CHECK(dot.find("label=\"plan 64x32, aliasing by view-class\"") != std::string::npos);
  CHECK(
      dot.find(
          "  p0 [label=\"0: bright\\nfullscreen (bloom)\", shape=box, style=\"rounded,filled\"") !=
      std::string::npos);
  CHECK(dot.find(
            "  p2 [label=\"2: debug\\nfullscreen\\nculled\", shape=box, style=\"rounded,dotted\", "
            "color=grey60, fontcolor=grey50];") != std::string::npos);
  CHECK(dot.find("  p3 [label=\"3: readback\\nfullscreen\\nside effect\"") != std::string::npos);
  CHECK(dot.find(
            "  r0 [label=\"scene.color\\nrgba16f 64x32\\nimported\", shape=ellipse, style=filled, "
            "fillcolor=\"#eeeeee\", peripheries=2];") != std::string::npos);
  CHECK(
      dot.find("  r1 [label=\"half\\nrgba16f 32x16\\nphysical #0\", shape=ellipse, style=filled") !=
      std::string::npos);
  CHECK(dot.find("  r2 [label=\"taa\\nrgba16f 64x32\\nphysical #1\\nhistory\"") !=
        std::string::npos);
  // Names are escaped inside DOT strings; culled resources are grey and dotted.
  CHECK(
      dot.find(
          "  r4 [label=\"dead \\\"x\\\"\\nr8 64x32\", shape=ellipse, style=dotted, color=grey60") !=
      std::string::npos);
  CHECK(dot.find("  r0 -> p0;\n") != std::string::npos);
  CHECK(dot.find("  p0 -> r1;\n") != std::string::npos);
  CHECK(dot.find("  r2 -> p1 [style=dashed, label=\"previous frame\"];\n") != std::string::npos);
  CHECK(dot.find("  p1 -> r2;\n") != std::string::npos);
  CHECK(dot.find("  r0 -> p2 [color=grey60];\n") != std::string::npos);
  CHECK(dot.find("  p2 -> r4 [color=grey60];\n") != std::string::npos);
}

TEST_CASE("plan text: the default table") {
  CHECK(planToText(samplePlan()) ==
        R"(plan 64x32: 4 passes (1 culled), 5 resources, 2 physical textures

passes (execution order)
  #  pass      kind        effect  reads        writes       status
  0  bright    fullscreen  bloom   scene.color  half
  1  taa       fullscreen  taa     half, taa    taa, output
  2  debug     fullscreen  -       scene.color  dead "x"     culled
  3  readback  fullscreen  -       output       -            side effect

resources
  resource     format   size   physical  lifetime  notes
  scene.color  rgba16f  64x32  -         0..2      imported
  half         rgba16f  32x16  #0        0..1
  taa          rgba16f  64x32  #1        1..1      history
  output       rgba8    64x32  -         1..3      imported
  dead "x"     r8       64x32  -         -         culled

physical textures (aliasing by view-class)
  id  storage  size   bytes     resources
  #0  rgba16f  32x16  4.0 KiB   half
  #1  rgba16f  64x32  32.0 KiB  taa (history, double-buffered)

memory: 36.0 KiB physical, 44.0 KiB unaliased (ratio 0.82, aliasing saves 8.0 KiB); at most 36.0 KiB alive at once
scene buffers: scene.color
)");
  CHECK(planToText(Plan{}) == R"(plan 0x0: 0 passes (0 culled), 0 resources, 0 physical textures

passes (execution order)
  (none)

resources
  (none)

physical textures (aliasing by view-class)
  (none)

memory: 0 B physical, 0 B unaliased
scene buffers: none
)");
}

TEST_CASE("plan text: byte sizes") {
  CHECK(humanBytes(0) == "0 B");
  CHECK(humanBytes(1023) == "1023 B");
  CHECK(humanBytes(1024) == "1.0 KiB");
  CHECK(humanBytes(8294400) == "7.9 MiB");
  CHECK(humanBytes(uint64_t(3) << 30) == "3.0 GiB");
}
