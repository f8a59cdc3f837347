// Messages an author meets first, through the real `fxgraph` binary (issue 15): every error of a
// broken chain in one run with a summary line; the unknown-effect error at the value with the
// search path once; an array's wrong length; bench honouring the chain's scene and keeping its
// table aligned; render's warning for --out-float on rgba8 and its note for a float resource in
// a PNG.
#include <doctest/doctest.h>

#ifdef FXGRAPH_CLI

#include <sstream>
#include <utility>
#include <vector>

#include "engine/core/image.h"
#include "tests/cli_runner.h"

namespace {

using namespace fx::test;  // fxgraph(), contains(), writeScratch(), kRepo

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("cli authoring: validate reports every error of reading and resolving in one run") {
  // An unknown chain key used to hide the entries' errors, and those the clamp warning.
  const std::string chain = writeScratch("all_errors.json", R"({"efects": 1,
 "effects": [
  {"effect": "negative", "params": {"amount": 5}},
  {"effect": "negative", "params": {"amuont": 0.5}},
  {"effect": "tint_gradient", "params": {"angle": "high"}},
  {"effect": "negativ"}
 ]})");
  const fx::test::CliRun r = fxgraph("validate --no-gl '" + chain + "'");
  CHECK(r.code == 1);
  // The warning, all four errors, the unknown effect at its value with the search path once
  // (run from the source tree, where "effects" and the source tree's effects folder are one
  // folder), then the note on what did not run.
  CHECK(lines(r.err) ==
        std::vector<std::string>{
            chain + ":3:47: warning: 'amount' out of range: 5 is above the maximum 1; clamped to 1",
            chain + ":1:2: error: unknown key 'efects' in chain; did you mean 'effects'?",
            chain + ":4:37: error: effect 'negative' has no parameter 'amuont'; did you mean "
                    "'amount'?",
            chain + ":5:51: error: expected a number for 'angle', got a string (\"high\")",
            chain + ":6:14: error: unknown effect 'negativ'; did you mean 'negative'? (search "
                    "path: effects)",
            chain + ": note: the mask and wiring checks left out the 3 effects with errors above",
            chain + ": note: the graph and shader checks did not run because of the errors above"});
  CHECK(contains(r.out, "1 file checked, 4 errors, 1 warning"));
}

TEST_CASE("cli authoring: plan and render report every stage's errors in one run") {
  // The issue's broken chain: an unknown key hid the entries' errors, those hid a mask error,
  // and that a clamp warning. Each command now lists all of them, then what it left out and a
  // summary line.
  const std::string chain = writeScratch("all_stages.json", R"({"efects": 1,
 "effects": [
  {"effect": "negative", "params": {"amount": 5}},
  {"effect": "negative", "params": {"amuont": 0.5}},
  {"effect": "negativ"},
  {"effect": "posterize", "mask": "nosuch"}
 ]})");
  // plan reads no scene for a chain without one; render renders it on the default scene, so the
  // mask error lists that scene's masks.
  const std::pair<std::string, std::string> commands[] = {
      {"plan", "unknown mask 'nosuch': neither the chain nor the scene declares masks"},
      {"render --size 64x36 --out '" + (fx::test::scratchDir() / "all_stages.png").string() + "'",
       "unknown mask 'nosuch' (the masks: 'window', 'circle', 'triangle', 'lshape')"}};
  for (const auto& item : commands) {
    const auto& command = std::get<0>(item);
    const auto& maskError = std::get<1>(item);
    INFO(command);
    const fx::test::CliRun r = fxgraph(command + " '" + chain + "'");
    CHECK(r.code == 1);
    CHECK(lines(r.err) ==
          std::vector<std::string>{
              chain + ":3:47: warning: 'amount' out of range: 5 is above the maximum 1; clamped "
                      "to 1",
              chain + ":1:2: error: unknown key 'efects' in chain; did you mean 'effects'?",
              chain + ":4:37: error: effect 'negative' has no parameter 'amuont'; did you mean "
                      "'amount'?",
              chain + ":5:14: error: unknown effect 'negativ'; did you mean 'negative'? (search "
                      "path: effects)",
              chain + ":6:35: error: " + maskError,
              chain + ": note: the mask and wiring checks left out the 2 effects with errors above",
              chain + ": note: the graph checks did not run because of the errors above",
              chain + ": 4 errors, 1 warning"});
  }
}

TEST_CASE("cli authoring: an array of the wrong length says how long it is") {
  writeScratch("arrays/len/l.glsl", "vec4 effect(vec2 uv, ivec2 pixel) { return vec4(0); }\n");
  const std::string effect =
      writeScratch("arrays/len/effect.json",
                   R"({"name": "len", "params": {"c": {"type": "color3", "default": [1, 0]}},
 "passes": [{"name": "m", "shader": "l.glsl", "inputs": {"src": "input"}}]})");
  const fx::test::CliRun r = fxgraph("validate --no-gl '" + effect + "'");
  CHECK(r.code == 1);
  CHECK(contains(r.err,
                 "effect.json:1:63: error: expected an array of 3 numbers for 'default', "
                 "got an array of 2"));
}

TEST_CASE("cli authoring: bench renders the chain's own scene, so masks resolve") {
  const std::string chain =
      writeScratch("bench_scene.json", R"({"scene": ")" + kRepo + R"(/assets/scenes/default.gltf",
 "effects": [{"effect": "negative", "mask": "window",
              "name": "a_negative_with_a_name_longer_than_the_column"}]})");
  const fx::test::CliRun r = fxgraph("bench '" + chain + "' --size 32x32 --frames 1");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(contains(r.out, " on " + kRepo + "/assets/scenes/default.gltf"));
  // The long name widens the pass column: "mode" starts where every row's mode starts.
  const std::vector<std::string> out = lines(r.out);
  size_t header = std::string::npos, row = std::string::npos;
  for (const std::string& l : out) {
    if (header == std::string::npos && contains(l, " pass ") && contains(l, " mode "))
      header = l.find(" mode ") + 1;
    if (contains(l, "a_negative_with_a_name_longer_than_the_column/")) {
      const size_t name = l.find("a_negative");
      row = l.find_first_not_of(' ', l.find(' ', name));
    }
  }
  REQUIRE(header != std::string::npos);
  CHECK(row == header);
}

TEST_CASE(
    "cli authoring: render warns that --out-float of rgba8 is 8-bit, and a float PNG is "
    "linear") {
  const std::string chain = writeScratch(
      "render_notes.json",
      R"({"input": ")" + kRepo +
          R"(/assets/images/input_small.png", "effects": [{"effect": "gaussian_blur"}]})");
  const std::string pfm = (fx::test::scratchDir() / "notes.pfm").string();
  fx::test::CliRun r = fxgraph("render '" + chain + "' --size 16x8 --out-float '" + pfm + "'");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(contains(r.err,
                 "fxgraph: warning: 'output' is rgba8, so --out-float and --hdr write its "
                 "8-bit values, clamped to [0, 1]"));
  const std::string png = (fx::test::scratchDir() / "notes.png").string();
  r = fxgraph("render '" + chain + "' --size 16x8 --resource gaussian_blur/h --out '" + png + "'");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(contains(r.out,
                 "gaussian_blur/h after 1 frame; linear values clamped to [0, 1], not "
                 "sRGB-encoded)"));
  CHECK_FALSE(contains(r.err, "warning"));
}

TEST_CASE("cli authoring: render --resource writes a scaled rgba8 resource at its own size") {
  // Before, the PNG of an rgba8 resource got the render's size, which read past the resource's
  // pixels when it was smaller.
  writeScratch("half8_effects/half8/effect.json",
               R"({"name": "half8", "passes": [
                 {"name": "small", "shader": "small.glsl", "format": "rgba8",
                  "size": {"scale": 0.5, "of": "src"}, "inputs": {"src": "input"}},
                 {"name": "up", "shader": "up.glsl", "inputs": {"small": "small"}}]})");
  writeScratch("half8_effects/half8/small.glsl",
               "vec4 effect(vec2 uv, ivec2 pixel) { return vec4(uv, 0.25, 1.0); }\n");
  writeScratch("half8_effects/half8/up.glsl",
               "vec4 effect(vec2 uv, ivec2 pixel) { return fx_sample(small, uv); }\n");
  const std::string chain = writeScratch(
      "half8.json", R"({"input": ")" + kRepo +
                        R"(/assets/images/input_small.png", "effect_path": ["half8_effects"],
                        "effects": [{"effect": "half8"}]})");
  const std::string png = (fx::test::scratchDir() / "half8.png").string();
  const fx::test::CliRun r =
      fxgraph("render '" + chain + "' --size 40x20 --resource half8/small --out '" + png + "'");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(contains(r.out, "(20x10, half8/small after 1 frame)"));
  auto img = fx::loadImage(png, fx::ColorSpace::raw);
  REQUIRE_MESSAGE(img.ok(), fx::errorText(img));
  CHECK(img->width == 20);
  CHECK(img->height == 10);
}

#endif
