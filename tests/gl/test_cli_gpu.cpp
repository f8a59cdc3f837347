// The GPU commands of the real `fxgraph` binary: render, validate and bench, headless.
#include <doctest/doctest.h>

#include <filesystem>

#ifdef FXGRAPH_CLI

#include "engine/core/image.h"
#include "engine/core/json_doc.h"
#include "tests/cli_runner.h"

namespace {

using namespace fx::test;  // fxgraph(), contains(), writeScratch(), kRepo

std::string negativeChain() {
  return writeScratch("neg.json", R"({"input": ")" + kRepo +
                                      R"(/assets/images/input_small.png",
 "effects": [{"effect": "negative"}]})");
}

}  // namespace

TEST_CASE("cli: render writes PNG, PFM and HDR files of the result") {
  const std::string chain = negativeChain();
  const std::string png = (fx::test::scratchDir() / "out.png").string();
  const std::string pfm = (fx::test::scratchDir() / "out.pfm").string();
  const std::string hdr = (fx::test::scratchDir() / "out.hdr").string();
  auto r = fxgraph("render '" + chain + "' --size 40x20 --frames 3 --out '" + png +
                   "' --out-float '" + pfm + "' --hdr '" + hdr + "'");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(contains(r.out, "(40x20, output after 3 frames)"));
  for (const std::string& f : {png, pfm, hdr}) {
    auto img = fx::loadImage(f, fx::ColorSpace::raw);
    REQUIRE_MESSAGE(img.ok(), fx::errorText(img));
    CHECK(img->width == 40);
    CHECK(img->height == 20);
  }
  // The PNG holds the rgba8 output bytes; the PFM the same values as floats.
  auto a = fx::loadImage(png, fx::ColorSpace::raw).value();
  auto b = fx::loadImage(pfm, fx::ColorSpace::raw).value();
  CHECK(a.pixel(7, 5)[1] == doctest::Approx(b.pixel(7, 5)[1]).epsilon(1e-6));
}

TEST_CASE("cli: render --out refuses a name that is not .png and points to the float options") {
  const std::string pfm = (fx::test::scratchDir() / "wrong.pfm").string();
  auto r = fxgraph("render '" + negativeChain() + "' --size 8x8 --out '" + pfm + "'");
  CHECK(r.code != 0);
  CHECK(contains(r.err, "--out-float FILE.pfm"));
  CHECK(!std::filesystem::exists(pfm));
}

TEST_CASE("cli: a chain with neither scene nor input renders the default scene") {
  const std::string chain = writeScratch("bare.json", R"({"effects": [{"effect": "negative"}]})");
  const std::string bare = (fx::test::scratchDir() / "bare.png").string();
  const std::string explicit_ = (fx::test::scratchDir() / "explicit.png").string();
  auto r = fxgraph("render '" + chain + "' --size 64x36 --out '" + bare + "'");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  r = fxgraph("render '" + chain + "' --size 64x36 --scene '" + kRepo +
              "/assets/scenes/default.gltf' --out '" + explicit_ + "'");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  auto a = fx::loadImage(bare, fx::ColorSpace::raw).value();
  auto b = fx::loadImage(explicit_, fx::ColorSpace::raw).value();
  CHECK(a.rgba == b.rgba);
}

TEST_CASE("cli: masks and areas on an input image, without a scene, are errors at the entry") {
  const std::string image = kRepo + "/assets/images/input_small.png";
  const std::string area = writeScratch("area_image.json", R"({"input": ")" + image + R"(",
 "effects": [{"effect": "negative", "area": {"center": [0, 0, 0], "size": 1}}]})");
  auto r = fxgraph("render '" + area + "'");
  CHECK(r.code == 1);
  CHECK(r.err == area +
                     ":2:14: error: the area of 'negative' needs a scene: pass --scene or set "
                     "\"scene\" in the chain\n" +
                     area + ": 1 error, 0 warnings\n");
  const std::string mask = writeScratch("mask_image.json", R"({"input": ")" + image + R"(",
 "masks": {"q": {"polygons": [[[0, 0, 0], [1, 0, 0], [1, 1, 0]]]}},
 "effects": [{"effect": "negative", "mask": "q"}]})");
  r = fxgraph("render '" + mask + "'");
  CHECK(r.code == 1);
  CHECK(r.err == mask +
                     ":3:14: error: the masks of this chain need a scene: pass --scene or set "
                     "\"scene\" in the chain\n" +
                     mask + ": 1 error, 0 warnings\n");
}

TEST_CASE("cli: render reports bad input with a location and wrong usage with exit 2") {
  const std::string broken =
      writeScratch("broken.json", "{\"effects\": [{\"effect\": \"negatve\"}]}");
  auto r = fxgraph("render '" + broken + "' --input '" + kRepo + "/assets/images/input_small.png'");
  CHECK(r.code == 1);
  CHECK(
      contains(r.err, broken + ":1:25: error: unknown effect 'negatve'; did you mean 'negative'?"));
  CHECK(fxgraph("render '" + broken + "' --frames 0").code == 2);
  CHECK(fxgraph("render '" + broken + "' --mode sideways").code == 2);
  CHECK(fxgraph("render").code == 2);
  for (const char* cmd : {"render", "validate", "bench"}) {
    auto help = fxgraph(std::string(cmd) + " --help");
    CHECK(help.code == 0);
    CHECK(contains(help.out, "Usage"));
  }
}

TEST_CASE("cli: validate maps a GLSL error in an included file to its line") {
  writeScratch("fx/broken/effect.json",
               R"({"passes": [{"name": "p", "shader": "main.glsl", "inputs": {"src": "input"}}]})");
  writeScratch("fx/broken/main.glsl",
               "// main\n#include \"lib/inc.glsl\"\nvec4 effect(vec2 uv, ivec2 pixel) {\n"
               "  return helper(fx_fetch(src, pixel));\n}\n");
  const std::string inc = writeScratch(
      "fx/broken/lib/inc.glsl", "// inc\n\nvec4 helper(vec4 c) {\n  return c * nothing;\n}\n");
  const std::string effect = (fx::test::scratchDir() / "fx/broken/effect.json").string();
  auto r = fxgraph("validate '" + effect + "'");
  CHECK(r.code == 1);
  CHECK_MESSAGE(contains(r.err, inc + ":4:"), r.err);
  CHECK(contains(r.err, "nothing"));
  auto good =
      fxgraph("validate '" + kRepo + "/effects/negative/effect.json' '" + negativeChain() + "'");
  CHECK_MESSAGE(good.code == 0, good.err);
  CHECK(contains(good.out, "2 files checked, 0 errors"));
}

TEST_CASE("cli: bench prints per-pass times, bytes and the copy baseline as JSON") {
  auto r = fxgraph("bench '" + negativeChain() + "' --size 32x32 --frames 3 --json --baselines");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  auto doc = fx::json::Document::parse(r.out, "bench.json");
  REQUIRE_MESSAGE(doc.ok(), fx::errorText(doc));
  const auto& j = doc->root().value();
  REQUIRE(j["runs"].size() == 4);  // chain, all-compute, all-fragment, copy
  const auto& pass = j["runs"][0]["passes"][0];
  CHECK(pass["name"] == "negative/invert");
  // 32x32 rgba16f read + rgba8 written.
  CHECK(pass["bytes"].get<long>() == 32 * 32 * 8 + 32 * 32 * 4);
  CHECK(pass["median_ms"].get<double>() > 0.0);
  CHECK(j["runs"][2]["passes"][0]["mode"] == "fragment");
  CHECK(j["runs"][3]["passes"][0]["name"] == "present");
}

TEST_CASE("cli: render with a directory as the scene is an error at that path, not an exception") {
  // The scene's file list for hot reload was read with an ifstream, whose read of a directory
  // threw std::ios_base::failure out of main ("basic_filebuf::underflow ...").
  const std::string dir = (fx::test::scratchDir() / "scene_dir").string();
  std::filesystem::create_directories(dir);
  const std::string png = (fx::test::scratchDir() / "dir_scene.png").string();
  const auto r = fxgraph("render " + kRepo + "/assets/chains/bench/post_default.json --scene '" +
                         dir + "' --size 16x16 --out '" + png + "'");
  CHECK(r.code == 1);
  CHECK_MESSAGE(contains(r.err, dir + ": error:"), r.err);
  CHECK_FALSE(contains(r.err, "basic_filebuf"));
  CHECK_FALSE(std::filesystem::exists(png));
}

#endif
