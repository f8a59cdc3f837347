// edge's geometry mode on the default scene: the chain reads scene.depth and scene.normal, so the
// scene pass renders them, and the lines fall where those buffers change (effects/edge,
// docs/effects/edge.md). tests/effects/test_edge.cpp checks the formulas on synthetic buffers.
#include "tests/scene_gl/scene_gl_util.h"

TEST_CASE("edge: geometry lines on the default scene lie where depth or normals change") {
  fx::test::glContext();
  auto renderer = std::make_unique<fx::gl::SceneChainRenderer>();
  fx::gl::SceneRenderSettings s = fx::test::untimedSettings(160, 90);
  s.scene = fx::test::defaultScene();
  const std::string chain = fx::test::writeScratch(
      "edge_geometry.json",
      R"({"output_format": "rgba16f", "effects": [{"effect": "edge", "params":
          {"luma": false, "geometry": 1, "image": 0, "color": [1, 0, 0]}}]})");
  REQUIRE(renderer->load(chain, s).ok());
  renderer->renderFrame(0.0, 1.0 / 60.0);
  fx::gl::Executor& ex = renderer->executor();
  auto out = ex.readImage(fx::graph::kOutput);
  auto depth = ex.readImage(fx::graph::kSceneDepth);
  auto normal = ex.readImage(fx::graph::kSceneNormal);
  REQUIRE(out.ok());
  REQUIRE(depth.ok());  // rendered because the geometry pass reads it
  REQUIRE(normal.ok());
  const int w = out->width, h = out->height;
  int lines = 0, unexplained = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const float e = out->pixel(x, y)[0];  // image 0, red lines: the strength itself
      CHECK(out->pixel(x, y)[1] == 0.0f);
      if (e < 0.5f) continue;
      ++lines;
      // A line needs a neighbour whose depth differs or whose normal turns by some degrees.
      bool change = false;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const float* d0 = depth->pixel(x, y);
        const float* d1 = depth->pixel(x + dx, y + dy);
        const float* n0 = normal->pixel(x, y);
        const float* n1 = normal->pixel(x + dx, y + dy);
        const double dot = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2];
        change |= d0[0] != d1[0] && std::abs(d0[0] - d1[0]) > 1e-5;
        change |= n0[3] != n1[3] || dot < std::cos(20.0 * 3.14159265 / 180.0);
      }
      unexplained += !change;
    }
  const double fraction = double(lines) / double((w - 2) * (h - 2));
  CAPTURE(fraction);
  CHECK(fraction > 0.005);  // the room's corners, the boxes and the spheres' outlines
  CHECK(fraction < 0.3);    // not everywhere: flat walls and floor have none
  CHECK(unexplained == 0);
}
