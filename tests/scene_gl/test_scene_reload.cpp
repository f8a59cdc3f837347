// Hot reload of the scene: a SceneChainRenderer under a HotReloader, on a copy of the default
// scene in a temp folder. An edit to the glTF (or its .bin) reloads the scene and changes the
// next frame; a broken one keeps the old scene's pixels and reports the file; a fix recovers. A
// chain edit meanwhile reloads the chain alone, on the same scene.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <thread>

#include "engine/gl/hot_reload.h"
#include "engine/gl/scene/scene_chain_renderer.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gl/hot_reload_wait.h"
#include "tests/scene_gl/scene_gl_util.h"

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string chainJson(double amount) {
  return R"({"scene": "default.gltf", "effects": [{"effect": "negative", "params": {"amount": )" +
         std::to_string(amount) + "}}]}";
}

struct SceneCopy {
  fs::path dir;
  SceneCopy() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("fx_scene_reload_" + std::to_string(rd()));
    fs::create_directories(dir);
    const fs::path src = fs::path(FXGRAPH_SOURCE_DIR) / "assets/scenes";
    fs::copy_file(src / "default.gltf", dir / "default.gltf");
    fs::copy_file(src / "default.bin", dir / "default.bin");
    write(dir / "chain.json", chainJson(0.0));
  }
  ~SceneCopy() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

// Mean luminance of this frame's scene.color (linear).
double sceneMean(fx::gl::SceneChainRenderer& r) {
  r.renderFrame(0.0, 1.0 / 60.0);
  auto img = r.executor().readImage(fx::graph::kSceneColor);
  REQUIRE_MESSAGE(img.ok(), fx::errorText(img));
  double sum = 0;
  for (size_t k = 0; k + 3 < img->rgba.size(); k += 4) sum += fx::test::luminance(&img->rgba[k]);
  return sum / double(img->rgba.size() / 4);
}

}  // namespace

TEST_CASE("scene hot reload: glTF and .bin edits reload the scene, broken ones keep it") {
  fx::test::glContext();
  SceneCopy c;
  fx::gl::SceneChainRenderer renderer;
  const fx::gl::SceneRenderSettings settings = fx::test::untimedSettings(160, 90);
  const std::string chain = (c.dir / "chain.json").string();
  REQUIRE_MESSAGE(renderer.load(chain, settings).ok(), "default scene copy loads");
  fx::gl::HotReloader hr(renderer, {fx::WatchBackend::automatic, 15});
  REQUIRE(hr.load().ok());
  const std::vector<std::string>& files = renderer.sceneFiles();
  CHECK(std::find(files.begin(), files.end(),
                  fx::FileWatcher::normalize((c.dir / "default.bin").string())) != files.end());
  const double lit = sceneMean(renderer);
  CHECK(lit > 0.0);
  const fx::gl::SceneRenderer* first = renderer.sceneRenderer();

  SUBCASE("a chain edit reloads the chain on the same scene, uniforms only") {
    write(c.dir / "chain.json", chainJson(1.0));
    auto r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK(r.uniformsOnly);
    CHECK(renderer.sceneRenderer() == first);
  }
  SUBCASE("lights off in the glTF: a darker frame; broken JSON keeps it; a fix recovers") {
    const std::string gltf = readText(c.dir / "default.gltf");
    const std::string dark =
        std::regex_replace(gltf, std::regex(R"("intensity": [0-9.]+)"), R"("intensity": 0.0)");
    REQUIRE(dark != gltf);
    write(c.dir / "default.gltf", dark);
    auto r = fx::test::waitReload(hr);
    REQUIRE_MESSAGE(r.ok, fx::formatErrors(hr.errors()));
    CHECK_FALSE(r.uniformsOnly);
    const double darker = sceneMean(renderer);
    CHECK(darker < 0.8 * lit);

    write(c.dir / "default.gltf", gltf.substr(0, gltf.size() / 2));  // half-written
    r = fx::test::waitReload(hr);
    CHECK_FALSE(r.ok);
    REQUIRE_FALSE(hr.errors().empty());
    CHECK(fs::path(hr.errors().front().loc.file).filename() == "default.gltf");
    CHECK(sceneMean(renderer) == doctest::Approx(darker));

    write(c.dir / "default.gltf", gltf);
    r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK(hr.errors().empty());
    CHECK(sceneMean(renderer) == doctest::Approx(lit));
  }
  SUBCASE("a truncated .bin keeps the scene; restoring it recovers") {
    const std::string bin = readText(c.dir / "default.bin");
    write(c.dir / "default.bin", bin.substr(0, bin.size() / 2));
    auto r = fx::test::waitReload(hr);
    CHECK_FALSE(r.ok);
    CHECK_FALSE(hr.errors().empty());
    CHECK(renderer.sceneRenderer() == first);
    CHECK(sceneMean(renderer) == doctest::Approx(lit));
    write(c.dir / "default.bin", bin);
    r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK(renderer.sceneRenderer() != first);  // a new scene renderer for the reloaded scene
    CHECK(sceneMean(renderer) == doctest::Approx(lit));
  }
}
