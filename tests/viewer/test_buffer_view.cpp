// The Texture window's display of the scene buffers that are not colours, on the headless
// context: scene.depth linearised on a log scale between the near and far planes the effects
// saw, normals and velocity as colours. Each displayed pixel is checked against the same mapping
// done in double precision from the buffer read back.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "app/buffer_view.h"
#include "engine/gl/scene/scene_chain_renderer.h"
#include "engine/gl/texture_upload.h"
#include "tests/gl/gl_test_context.h"

namespace {

using fx::viewer::BufferKind;

// effects/common/camera.glsl's fx_linear_depth, clamped to [near, far] as the display is.
double linearDepth(double d, const float* proj, double nearPlane, double farPlane) {
  const double ndc = 2.0 * std::max(d, 0.0) - 1.0;
  const double z = (ndc * proj[15] - proj[14]) / (ndc * proj[11] - proj[10]);
  return z < farPlane ? std::max(z, nearPlane) : farPlane;
}

// The expected display value of channel `c` for raw texel `v`.
double expected(BufferKind kind, const float* v, int c, const fx::gl::FrameInputs& cam) {
  if (c == 3) return 1.0;
  double x = 0.0;
  if (kind == BufferKind::depth) {
    const double z = linearDepth(v[0], cam.proj, cam.nearPlane, cam.farPlane);
    x = v[0] < 1.0 ? std::log(z / cam.nearPlane) / std::log(double(cam.farPlane) / cam.nearPlane)
                   : 1.0;
  } else if (kind == BufferKind::normal) {
    x = v[3] > 0.0f ? 0.5 + 0.5 * v[c] : 0.0;
  } else {
    x = c < 2 ? 0.5 + v[c] / fx::viewer::BufferView::kVelocitySpan : 0.5;
  }
  return std::clamp(x, 0.0, 1.0);
}

}  // namespace

TEST_CASE("buffer view: depth, normal and velocity shown as their documented mappings") {
  fx::test::glContext();
  const std::string repo = FXGRAPH_SOURCE_DIR;
  // ssao reads depth and normals, motion_blur velocity, so the scene pass renders all three.
  const std::string chain = R"({"scene": ")" + repo + R"(/assets/scenes/default.gltf",
    "effects": [{"effect": "ssao", "params": {"quality": "low"}},
                {"effect": "motion_blur", "params": {"quality": "low"}}]})";
  fx::gl::SceneRenderSettings settings;
  settings.render.width = 96;
  settings.render.height = 54;
  settings.render.timers = false;
  fx::gl::SceneChainRenderer renderer;
  const fx::Status loaded =
      renderer.load(fx::effect::ChainSource::text(chain, repo + "/buffer_view.json"), settings);
  REQUIRE_MESSAGE(loaded, fx::formatErrors(loaded.errors()));
  renderer.renderFrame(1.0, 0.1);
  renderer.renderFrame(1.1, 0.1);  // the animated objects move: velocity is not all zero
  const fx::gl::FrameInputs& camera = renderer.lastFrame();
  CHECK(camera.farPlane > camera.nearPlane);

  fx::viewer::BufferView view;
  for (const char* name : {"scene.depth", "scene.normal", "scene.velocity"}) {
    INFO(name);
    const int r = renderer.plan().findResource(name);
    REQUIRE(r >= 0);
    const fx::graph::PlanResource& res = renderer.plan().resources[size_t(r)];
    const BufferKind kind = fx::viewer::bufferKind(name, false);
    const uint32_t shown =
        view.toDisplay(renderer.executor().texture(name), res.width, res.height, kind, camera);
    REQUIRE_MESSAGE(shown != 0, view.error());
    auto raw = renderer.executor().readImage(name);
    REQUIRE(raw);
    const fx::Image display =
        fx::gl::readTexture(shown, fx::graph::Format::rgba8, res.width, res.height);
    double worst = 0.0, lo = 1.0, hi = 0.0;
    for (int y = 0; y < res.height; ++y)
      for (int x = 0; x < res.width; ++x)
        for (int c = 0; c < 4; ++c) {
          const double want = expected(kind, raw->pixel(x, y), c, camera);
          worst = std::max(worst, std::abs(display.pixel(x, y)[c] - want));
          if (c == 0) lo = std::min(lo, want), hi = std::max(hi, want);
        }
    // RGBA8 rounding, plus the GPU's fp32 log against double.
    CHECK(worst <= 0.6 / 255.0 + 1e-4);
    // The picture is not flat, so the check sees real content (only the animated objects move).
    CHECK(hi - lo > (kind == BufferKind::velocity ? 1.0 / 255.0 : 0.05));
    CHECK(!fx::viewer::bufferCaption(kind, camera).empty());
  }
  CHECK(fx::viewer::bufferKind("bloom/down[1]", false) == BufferKind::color);
  CHECK(fx::viewer::bufferCaption(BufferKind::color, camera).empty());
  CHECK(fx::viewer::bufferCaption(BufferKind::depth, camera).find("near ") != std::string::npos);
}
