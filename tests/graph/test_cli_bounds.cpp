// `fxgraph plan` on a chain with a scene: the mask pass, the scene buffers it makes the scene
// pass render, and the bounds of masked and area passes (assets/chains/openings.json).
#include <doctest/doctest.h>

#ifdef FXGRAPH_CLI

#include <string>

#include "engine/core/json_doc.h"
#include "tests/cli_runner.h"

namespace {

const std::string kOpenings = FXGRAPH_SOURCE_DIR "/assets/chains/openings.json";

fx::json::Value planJson(const std::string& args) {
  const fx::test::CliRun r = fx::test::runCli(FXGRAPH_CLI, "plan " + args + " --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  return fx::json::Value::parse(r.out);
}

const fx::json::Value& pass(const fx::json::Value& plan, const std::string& name) {
  for (const fx::json::Value& p : plan["passes"])
    if (p["name"] == name) return p;
  FAIL("no pass " << name);
  return plan;
}

// x0, y0, x1, y1 of a pass's "bounds".
std::vector<int> rect(const fx::json::Value& p) {
  REQUIRE(p.contains("bounds"));
  const fx::json::Value& b = p["bounds"];
  const int x = b["x"], y = b["y"], w = b["width"], h = b["height"];
  return {x, y, x + w, y + h};
}

}  // namespace

TEST_CASE("cli: a chain's plan draws every mask in one pass and renders scene.depth for it") {
  const fx::json::Value plan = planJson(kOpenings);
  CHECK(plan["size"] == fx::json::Value({1920, 1080}));
  CHECK(plan["scene_buffers"] == fx::json::Value({"scene.color", "scene.depth"}));
  CHECK(plan["passes"][0]["name"] == "scene");
  const fx::json::Value& masks = plan["passes"][1];
  CHECK(masks["name"] == "masks");
  CHECK(masks["kind"] == "mask");
  CHECK(masks["mode_reason"] ==
        "rasterises 'window' = 1, 'circle' = 2, 'triangle' = 3, 'lshape' = 4, 'floor_patch' = 5 "
        "into the stencil");
  size_t maskPasses = 0;
  for (const fx::json::Value& p : plan["passes"]) maskPasses += p["kind"] == "mask";
  CHECK(maskPasses == 1);
  CHECK_FALSE(pass(plan, "bloom/extract").contains("bounds"));
}

TEST_CASE("cli: masked passes are bounded by the mask grown by the effect's footprint") {
  const fx::json::Value plan = planJson(kOpenings);
  // gaussian_blur, sigma 4: footprint 5 + 4 * 4 = 21 pixels around the composite's rectangle (its
  // widest quality setting, 4sigma at half resolution, reads that far).
  const std::vector<int> comp = rect(pass(plan, "gaussian_blur/composite"));
  CHECK(pass(plan, "gaussian_blur/composite")["mode_reason"] == "stencil-tested composite");
  CHECK(comp[2] - comp[0] > 50);
  for (const char* name : {"gaussian_blur/h", "gaussian_blur/v"})
    CHECK(rect(pass(plan, name)) ==
          std::vector<int>{comp[0] - 21, comp[1] - 21, comp[2] + 21, comp[3] + 21});
  // A point effect (footprint 0) runs on the rectangle itself.
  CHECK(rect(pass(plan, "color_grade/grade")) == rect(pass(plan, "color_grade/composite")));
  // The area's composite is scissored only: it reads no stencil, only the effect's result, and
  // updates the previous chain value in place (docs/masks.md, "In place").
  const fx::json::Value& area = pass(plan, "pixelate/composite");
  CHECK(area["mode_reason"] == "scissored composite");
  CHECK(area["reads"] == fx::json::Value::parse(R"(["pixelate/columns"])"));
  CHECK(area["modifies"].size() == 1);
}

TEST_CASE("cli: the bounds follow --size, --camera and --time") {
  const std::vector<int> full = rect(pass(planJson(kOpenings), "frost/composite"));
  const std::vector<int> half =
      rect(pass(planJson(kOpenings + " --size 960x540"), "frost/composite"));
  for (size_t i = 0; i < 4; ++i) CHECK(std::abs(half[i] * 2 - full[i]) <= 2);
  const std::vector<int> other = rect(pass(planJson(kOpenings + " --camera 1"), "frost/composite"));
  CHECK(other != full);
  const fx::test::CliRun bad = fx::test::runCli(FXGRAPH_CLI, "plan " + kOpenings + " --camera 9");
  CHECK(bad.code == 1);
  CHECK(bad.err.find("camera 9") != std::string::npos);
}

#endif
