// The default chain on the default scene (what `make run` renders), HDR emitters in
// scene.color, and the CLI's scene options.
#include <algorithm>
#include <memory>
#include <regex>

#include "engine/core/image.h"
#include "tests/scene_gl/scene_gl_util.h"

#include <glm/gtc/matrix_transform.hpp>

namespace {

using fx::test::kRepo;

// Share of pixels whose brightest channel exceeds `level`, and the brightest value.
std::pair<double, float> above(const fx::Image& img, float level) {
  size_t n = 0;
  float peak = 0.0f;
  for (size_t k = 0; k < img.rgba.size(); k += 4) {
    const float m = std::max({img.rgba[k], img.rgba[k + 1], img.rgba[k + 2]});
    peak = std::max(peak, m);
    n += m > level ? 1 : 0;
  }
  return {double(n) / double(img.rgba.size() / 4), peak};
}

// Loads the chain at `path` (in the repository) on its own scene, the chain's "scene" and not
// its "input" image, at 160x90 without timers.
// The context comes first: a renderer holds GL objects from its construction.
std::unique_ptr<fx::gl::SceneChainRenderer> loadOnItsScene(const std::string& path) {
  fx::test::glContext();
  auto r = std::make_unique<fx::gl::SceneChainRenderer>();
  const fx::gl::SceneRenderSettings s = fx::test::untimedSettings(160, 90);
  REQUIRE_MESSAGE(r->load(kRepo + "/" + path, s).ok(), path);
  REQUIRE(r->scene() != nullptr);
  return r;
}

}  // namespace

TEST_CASE("scene_gl: the default chain renders the default scene") {
  const auto owned = loadOnItsScene("assets/chains/default.json");
  fx::gl::SceneChainRenderer& r = *owned;
  // ssao reads depth and normals, depth_of_field depth, motion_blur velocity and depth: the
  // scene pass renders all four buffers because they are read.
  CHECK(r.plan().sceneBuffers ==
        std::vector<std::string>{"scene.color", "scene.depth", "scene.normal", "scene.velocity"});
  r.renderFrame(0.0, 1.0 / 60.0);
  auto color = r.executor().readImage("scene.color");
  REQUIRE(color.ok());
  // The doc's estimate is 5 % above 1 at exposure 0 (docs/default-scene.md): emitters of 3..40.
  const auto [share, peak] = above(color.value(), 1.0f);
  MESSAGE("default scene: " << share * 100 << " % of scene.color above 1, peak " << peak);
  CHECK(share > 0.01);
  CHECK(share < 0.2);
  CHECK(peak > 8.0f);  // the ceiling strips alone are 8
  auto out = r.executor().readImage("output");
  REQUIRE(out.ok());
  double sum = 0.0;
  for (size_t k = 0; k < out->rgba.size(); k += 4) sum += fx::test::luminance(&out->rgba[k]);
  const double mean = sum / double(out->rgba.size() / 4);
  MESSAGE("default chain output: mean luminance " << mean);
  CHECK(mean > 0.1);  // neither black nor washed out
  CHECK(mean < 0.8);
}

TEST_CASE("scene_gl: a chain without the scene-buffer effects renders scene.color only") {
  // assets/chains/bench/post_default.json (bloom, grade, tint, tonemap) reads no depth,
  // normals or velocity, so the scene pass renders none of them on the same scene.
  const auto owned = loadOnItsScene("assets/chains/bench/post_default.json");
  fx::gl::SceneChainRenderer& r = *owned;
  CHECK(r.plan().sceneBuffers == std::vector<std::string>{"scene.color"});
  r.renderFrame(0.0, 1.0 / 60.0);
  CHECK(r.executor().texture("scene.depth") == 0);
  CHECK(r.executor().texture("scene.normal") == 0);
  CHECK(r.executor().texture("scene.velocity") == 0);
}

TEST_CASE("scene_gl: CornellBox's emitter gives HDR values in scene.color") {
  if (!fx::test::haveSamples()) return;
  // From inside the box, looking up at the light panel (emissiveStrength 100) under the ceiling.
  fx::gl::SceneRendererOptions options;
  fx::scene::Camera cam;
  cam.yfov = 1.0f;
  cam.znear = 1.0f;
  cam.zfar = 2000.0f;
  cam.world = glm::inverse(
      glm::lookAt(glm::vec3(-278, 200, -100), glm::vec3(-278, 547.9, -279.5), glm::vec3(0, 0, -1)));
  options.customCamera = cam;
  auto f = fx::test::renderScene(kRepo + "/../shared/gltf-samples/CornellBox/CornellBox.glb", {},
                                 160, 90, 0.0, 1.0 / 60.0, options);
  REQUIRE_MESSAGE(f.ok(), fx::errorText(f));
  const auto [share, peak] = above(f->color, 1.0f);
  MESSAGE("CornellBox: " << share * 100 << " % above 1, peak " << peak);
  CHECK(peak > 50.0f);  // emissive 1 x strength 100, plus the default light
  CHECK(share > 0.01);
}

#ifdef FXGRAPH_CLI
TEST_CASE("scene_gl: fxgraph render --scene --camera --time") {
  const std::string chain = kRepo + "/assets/chains/default.json";
  const std::string png = (fx::test::scratchDir() / "scene.png").string();
  auto ok = fx::test::runCli(FXGRAPH_CLI, "render '" + chain + "' --scene '" + kRepo +
                                              "/assets/scenes/default.gltf' --camera 1 --time "
                                              "1.5 --frames 2 --size 64x36 --out '" +
                                              png + "'");
  REQUIRE_MESSAGE(ok.code == 0, ok.err);
  CHECK(ok.out.find("(64x36, output after 2 frames)") != std::string::npos);
  auto img = fx::loadImage(png, fx::ColorSpace::raw);
  REQUIRE(img.ok());
  CHECK(img->width == 64);

  auto badCamera = fx::test::runCli(FXGRAPH_CLI, "render '" + chain + "' --camera 7 --size 8x8");
  CHECK(badCamera.code == 1);
  CHECK(badCamera.err.find("default.gltf: error: camera 7 does not exist: the scene has 3 "
                           "cameras (0..2)") != std::string::npos);
  auto missing = fx::test::runCli(FXGRAPH_CLI, "render '" + chain + "' --scene nowhere.gltf");
  CHECK(missing.code == 1);
  CHECK(missing.err.find("nowhere.gltf") != std::string::npos);

  // The plan of a chain with a scene shows its scene pass and what it renders.
  auto plan = fx::test::runCli(FXGRAPH_CLI, "plan '" + chain + "'");
  REQUIRE(plan.code == 0);
  CHECK(std::regex_search(plan.out, std::regex("\n +0 +scene +scene ")));
  CHECK(plan.out.find("scene buffers: scene.color, scene.depth, scene.normal, scene.velocity\n") !=
        std::string::npos);
  auto post =
      fx::test::runCli(FXGRAPH_CLI, "plan '" + kRepo + "/assets/chains/bench/post_default.json'");
  REQUIRE(post.code == 0);
  CHECK(post.out.find("scene buffers: scene.color\n") != std::string::npos);
}
#endif
