// A plan whose textures the driver cannot allocate (GL_OUT_OF_MEMORY within the graph's limits:
// a 16384x16384 rgba32f pass is 4 GiB, past what llvmpipe accepts for one texture) is an error
// naming the resource, and the running plan keeps running with every texture it had.
#include <doctest/doctest.h>

#include <glad/gl.h>

#include <string>

#include "engine/gl/chain_renderer.h"
#include "tests/cli_runner.h"
#include "tests/error_id_lists.h"
#include "tests/gl/gl_test_context.h"

namespace {

const char* kHuge = R"({"name": "huge", "passes": [
  {"name": "big", "shader": "copy.glsl", "inputs": {"src": "input"}, "format": "rgba32f",
   "size": {"width": 16384, "height": 16384}},
  {"name": "out", "shader": "copy.glsl", "inputs": {"src": "big"}}]})";
const char* kCopy = "vec4 effect(vec2 uv, ivec2 pixel) { return texture(src, uv); }\n";

fx::gl::RenderSettings settings() {
  fx::gl::RenderSettings s;
  s.inputImage.width = 8;
  s.inputImage.height = 4;
  for (int i = 0; i < 8 * 4 * 4; ++i) s.inputImage.rgba.push_back(float(i % 7) / 7.0f);
  s.searchPath = {fx::test::scratchDir().string() + "/oom_effects",
                  std::string(FXGRAPH_SOURCE_DIR) + "/effects"};
  s.timers = false;
  return s;
}

}  // namespace

TEST_CASE("out of memory: a plan the driver can't allocate is an error, the running one stays") {
  fx::test::glContext();
  const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  fx::test::writeScratch("oom_effects/huge/effect.json", kHuge);
  fx::test::writeScratch("oom_effects/huge/copy.glsl", kCopy);
  const std::string small = fx::test::writeScratch(
      "oom_small.json", R"({"effects": [{"effect": "negative"}], "output_format": "rgba16f"})");
  const std::string huge = fx::test::writeScratch(
      "oom_huge.json", R"({"effects": [{"effect": "huge"}], "output_format": "rgba16f"})");

  fx::gl::ChainRenderer r;
  const fx::gl::RenderSettings s = settings();
  REQUIRE(r.load(small, s).ok());
  r.renderFrame(0.0, 0.0);
  const auto before = r.executor().readImage("output");
  REQUIRE(before.ok());
  const fx::gl::ExecutorStats statsBefore = r.executor().stats();

  const fx::Status st = r.load(huge, s);
  if (renderer.find("llvmpipe") == std::string::npos && st.ok()) {
    MESSAGE("this driver (" << renderer << ") allocated the 4 GiB texture: nothing to check");
    return;
  }
  REQUIRE_FALSE(st.ok());
  const std::vector<std::string> ids = fx::test::errorIds(st);
  REQUIRE(ids.size() == 1);
  CHECK(ids[0].find(": exec_out_of_memory") != std::string::npos);
  CHECK(st.error().message ==
        "the GL driver cannot allocate a 16384x16384 rgba32f texture (4096 MiB) for 'huge/big'; "
        "the previous plan, if any, keeps running");

  // The small chain still renders the same picture from the same textures.
  r.renderFrame(1.0, 1.0);
  const auto after = r.executor().readImage("output");
  REQUIRE(after.ok());
  CHECK(after->rgba == before->rgba);
  const fx::gl::ExecutorStats statsAfter = r.executor().stats();
  CHECK(statsAfter.textures == statsBefore.textures);
  CHECK(statsAfter.textureAllocations == statsBefore.textureAllocations);
  // And a chain that fits loads after the failure.
  CHECK(r.load(small, s).ok());
}
