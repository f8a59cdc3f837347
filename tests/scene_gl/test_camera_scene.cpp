// The camera helpers (effects/common/camera.glsl) see the camera the scene was rendered with:
// SceneRenderer::fillCamera sets fx_view, fx_proj and their inverses consistently with
// fx_view_proj. The default scene, through tests/effects/camera_probe.
#include <algorithm>

#include "tests/scene_gl/scene_gl_util.h"

namespace {

constexpr int kCameraW = 96, kCameraH = 54;

struct ProbeFrame {
  fx::Image out, depth;
  fx::gl::SceneView view;
};

ProbeFrame renderProbe(const std::string& what, double t) {
  fx::test::glContext();
  const std::string chain = fx::test::writeScratch(
      "camera_probe_" + what + ".json",
      "{\"effect_path\": [\"" + std::string(FXGRAPH_SOURCE_DIR) +
          "/tests/effects\"], \"output_format\": \"rgba32f\", \"effects\": [{\"effect\": "
          "\"camera_probe\", \"params\": {\"what\": \"" +
          what + "\"}}]}");
  fx::gl::SceneChainRenderer renderer;
  fx::gl::SceneRenderSettings s = fx::test::untimedSettings(kCameraW, kCameraH);
  s.scene = fx::test::defaultScene();
  const fx::Status st = renderer.load(chain, s);
  REQUIRE_MESSAGE(st.ok(), fx::errorText(st));
  renderer.renderFrame(t, 1.0 / 60.0);
  ProbeFrame f;
  auto out = renderer.executor().readImage(fx::graph::kOutput);
  auto depth = renderer.executor().readImage(fx::graph::kSceneDepth);
  REQUIRE(out.ok());
  REQUIRE(depth.ok());
  f.out = std::move(out.value());
  f.depth = std::move(depth.value());
  f.view = renderer.sceneRenderer()->view(t, float(kCameraW) / float(kCameraH));
  return f;
}

}  // namespace

TEST_CASE("scene_gl: the camera helpers agree with the scene's view-projection") {
  const double t = 1.0;
  const ProbeFrame world = renderProbe("world", t);
  const glm::mat4 inv = glm::inverse(world.view.viewProj);
  int checked = 0;
  for (int y = 0; y < kCameraH; ++y)
    for (int x = 0; x < kCameraW; ++x) {
      const float d = world.depth.pixel(x, y)[0];
      if (d >= 1.0f) continue;
      const glm::vec4 ndc((float(x) + 0.5f) / float(kCameraW) * 2.0f - 1.0f,
                          (float(kCameraH - 1 - y) + 0.5f) / float(kCameraH) * 2.0f - 1.0f,
                          2.0f * d - 1.0f, 1.0f);
      const glm::vec4 h = inv * ndc;
      const glm::vec3 want = glm::vec3(h) / h.w;
      const float* g = world.out.pixel(x, y);
      // Two fp32 reconstructions of one point: both lose digits like 1 / (1 - ndc) near the
      // far plane; 1e-3 of the distance bounds that for the default scene's depths (under 50
      // near planes), while a wrong matrix is off by metres.
      const double tol = 1e-3 * double(glm::length(want - world.view.position)) + 1e-4;
      CHECK(double(glm::length(glm::vec3(g[0], g[1], g[2]) - want)) <= tol);
      ++checked;
    }
  CHECK(checked > kCameraW * kCameraH / 4);
  const ProbeFrame eye = renderProbe("eye", t);
  const float* e = eye.out.pixel(kCameraW / 2, kCameraH / 2);
  CHECK(double(glm::length(glm::vec3(e[0], e[1], e[2]) - eye.view.position)) <= 1e-5);
}
