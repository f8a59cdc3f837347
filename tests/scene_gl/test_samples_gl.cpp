// Every shared third-party model renders: geometry covers part of the image, the shading varies,
// and scene.depth holds view distances inside the camera's view of the model's bounds.
#include <algorithm>
#include <array>

#include "tests/scene_gl/scene_gl_util.h"

namespace {

using fx::test::renderScene;

struct Model {
  const char* file;
  double minCoverage;  // fraction of the 160x90 image with geometry
};

// Coverage floors are about half of what each model covers from its camera (the file's first,
// else the default camera) at 160x90, so a framing change still passes but a miss fails.
const Model kModels[] = {
    {"Box/Box.gltf", 0.12},
    {"BoxTextured/BoxTextured.gltf", 0.12},
    {"BoxAnimated/BoxAnimated.gltf", 0.12},
    {"Cameras/Cameras.gltf", 0.035},
    {"SimpleSkin/SimpleSkin.gltf", 0.09},
    {"FlightHelmet/FlightHelmet.gltf", 0.05},
    {"Fox/Fox.glb", 0.02},
    {"KenneyAlien/alien.glb", 0.06},
    {"CornellBox/CornellBox.glb", 0.12},
    {"DepthOfFieldExample/DepthOfFieldExample.glb", 0.04},
};

// Luminance variance over the image must exceed this: a flat fill has 0. The least varied
// model (FlightHelmet, small and dark: 1.1e-3) is twice above it.
constexpr double kMinVariance = 5e-4;

// View-space distance of a depth-buffer value under `projection` (perspective or orthographic).
double viewDistance(float depth, const glm::mat4& p) {
  const double ndc = 2.0 * double(depth) - 1.0;
  // clip.z = p22 * z + p32, clip.w = p23 * z + p33 for a view-space point at z (negative ahead).
  const double z =
      (double(p[3][2]) - ndc * double(p[3][3])) / (ndc * double(p[2][3]) - double(p[2][2]));
  return -z;
}

// The range of view distances the scene's t = 0 bounds span, clipped to the camera's planes.
std::array<double, 2> boundsDistances(const fx::scene::Scene& s, const fx::gl::SceneView& v) {
  double lo = 1e30, hi = -1e30;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 c((k & 1) ? s.boundsMax.x : s.boundsMin.x,
                      (k & 2) ? s.boundsMax.y : s.boundsMin.y,
                      (k & 4) ? s.boundsMax.z : s.boundsMin.z);
    const double d = -double((v.view * glm::vec4(c, 1.0f)).z);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {std::max(lo, double(v.znear)), std::min(hi, double(v.zfar))};
}

void checkModel(const std::string& path, double minCoverage, int camera) {
  fx::gl::SceneRendererOptions options;
  options.camera = camera;
  auto f = renderScene(path, {"depth"}, 160, 90, 0.0, 1.0 / 60.0, options);
  REQUIRE_MESSAGE(f.ok(), fx::errorText(f));
  REQUIRE(!f->depth.rgba.empty());
  const double cover = fx::test::coverage(f->depth);
  const double variance = fx::test::colorVariance(f->color);
  CHECK_MESSAGE(cover > minCoverage, path << ": coverage " << cover);
  CHECK_MESSAGE(variance > kMinVariance, path << ": variance " << variance);

  fx::gl::SceneRenderer& r = *f->renderer->sceneRenderer();
  const fx::gl::SceneView view = r.view(0.0, 160.0f / 90.0f);
  const auto [lo, hi] = boundsDistances(*f->renderer->scene(), view);
  double seenLo = 1e30, seenHi = -1e30;
  for (size_t k = 0; k < f->depth.rgba.size(); k += 4) {
    const float d = f->depth.rgba[k];
    if (d >= 1.0f) continue;
    const double z = viewDistance(d, view.projection);
    seenLo = std::min(seenLo, z);
    seenHi = std::max(seenHi, z);
  }
  // depth32f: the distance error is far below 0.1 % of the far end of the bounds.
  const double tol = 1e-3 * hi;
  MESSAGE(path << ": coverage " << cover << ", variance " << variance << ", depth " << seenLo
               << ".." << seenHi << " within bounds " << lo << ".." << hi);
  CHECK(seenLo >= lo - tol);
  CHECK(seenHi <= hi + tol);
  CHECK(seenHi > seenLo);  // not a flat card: the depth buffer resolves the model's depth
  // FlightHelmet's lenses are the set's only BLEND material: drawn, after the opaque parts.
  if (path.find("FlightHelmet") != std::string::npos) CHECK(r.stats().blendedDraws > 0);
  CHECK(r.stats().draws > 0);
}

}  // namespace

TEST_CASE("scene_gl: every shared model renders with coverage, shading and its depth range") {
  if (!fx::test::haveSamples()) return;
  for (const Model& m : kModels) {
    const std::string path = fx::test::samplesDir() + "/" + m.file;
    CAPTURE(path);
    checkModel(path, m.minCoverage, -1);
  }
}

TEST_CASE("scene_gl: the orthographic camera of Cameras.gltf renders") {
  if (!fx::test::haveSamples()) return;
  checkModel(fx::test::samplesDir() + "/Cameras/Cameras.gltf", 0.05, 1);  // covers 0.1
}
