// Hot reload under file-system faults (issue 16, docs/reliability.md "Hot reload under faults"),
// through the engine's reload API on the headless context: a file truncated mid-write, replaced
// by a directory, made unreadable, replaced through a symlink, renamed away by an editor and
// written anew, or grown to 10 MB. Each time the last good state keeps rendering and the error
// names the file; the next good save recovers.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "engine/gl/hot_reload.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gl/hot_reload_wait.h"
#include "tests/test_files.h"

namespace fs = std::filesystem;
using fx::test::writeFile;

namespace {

// r += `add`: the first pixel's red tells which version of the shader runs.
std::string shader(const std::string& add) {
  return "vec4 effect(vec2 uv, ivec2 pixel) {\n  vec4 c = fx_fetch(src, pixel);\n  return "
         "vec4(c.r + " +
         add + ", c.gba);\n}\n";
}

const char* kEffect =
    R"({"name": "a", "params": {"k": {"type": "float", "default": 0.0}},
  "passes": [{"name": "p", "shader": "a.glsl", "inputs": {"src": "input"}}]})";

struct FaultFixture {
  fs::path dir;
  fx::gl::ChainRenderer renderer;
  std::unique_ptr<fx::gl::ChainFileTarget> target;
  std::unique_ptr<fx::gl::HotReloader> hr;

  FaultFixture() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("fx_reload_faults_" + std::to_string(rd()));
    writeFile(dir / "effects/a/effect.json", kEffect);
    writeFile(dir / "effects/a/a.glsl", shader("0.25"));
    writeFile(dir / "chain.json", R"({"effects": [{"effect": "a"}]})");
    fx::gl::RenderSettings s;
    s.inputImage.width = s.inputImage.height = 4;
    s.inputImage.rgba.assign(64, 0.25f);
    s.searchPath = {(dir / "effects").string()};
    s.timers = false;
    target = std::make_unique<fx::gl::ChainFileTarget>(renderer, (dir / "chain.json").string(), s);
    hr = std::make_unique<fx::gl::HotReloader>(
        *target, fx::FileWatchOptions{fx::WatchBackend::automatic, 15});
  }
  ~FaultFixture() {
    std::error_code ec;
    fs::permissions(glsl(), fs::perms::owner_all, ec);
    fs::remove_all(dir, ec);
  }
  [[nodiscard]] fs::path glsl() const { return dir / "effects/a/a.glsl"; }

  // The first pixel's red channel of a fresh frame (8-bit output).
  float red() {
    renderer.renderFrame(0.0, 1.0 / 60.0);
    auto out = renderer.executor().readImage(fx::graph::kOutput);
    REQUIRE_MESSAGE(out.ok(), fx::errorText(out));
    return out->pixel(0, 0)[0];
  }
  // A fault: the reload fails, names `file`, and the last good shader keeps rendering.
  void expectKept(const fs::path& file, float red0, bool now = false) {
    const fx::gl::HotReloadResult r = now ? hr->reloadNow() : fx::test::waitReload(*hr);
    CHECK_FALSE(r.ok);
    REQUIRE_FALSE(hr->errors().empty());
    CHECK(fs::path(hr->errors().front().loc.file).filename() == file.filename());
    CHECK(red() == doctest::Approx(red0).epsilon(0.6 / 255).scale(1));
  }
  // The fix: the reload succeeds and the new shader runs.
  void expectRecovered(float red1) {
    CHECK(fx::test::waitReload(*hr).ok);
    CHECK(hr->errors().empty());
    CHECK(red() == doctest::Approx(red1).epsilon(0.6 / 255).scale(1));
  }
};

}  // namespace

TEST_CASE("hot reload faults: the last good state renders through every fault, then recovers") {
  fx::test::glContext();
  FaultFixture f;
  REQUIRE_MESSAGE(f.hr->load().ok(), fx::formatErrors(f.hr->errors()));
  REQUIRE(f.red() == doctest::Approx(0.5).epsilon(0.6 / 255));

  SUBCASE("an effect JSON truncated mid-write") {
    const fs::path json = f.dir / "effects/a/effect.json";
    writeFile(json, std::string(kEffect).substr(0, 40));
    f.expectKept(json, 0.5f);
    writeFile(json, kEffect);
    f.expectRecovered(0.5f);
  }
  SUBCASE("a shader replaced by a directory") {
    fs::remove(f.glsl());
    fs::create_directories(f.glsl() / "inside");
    // The effect's "shader" value names a file that is not one: the error is at that value.
    f.expectKept(f.dir / "effects/a/effect.json", 0.5f);
    fs::remove_all(f.glsl());
    writeFile(f.glsl(), shader("0.5"));
    f.expectRecovered(0.75f);
  }
  SUBCASE("a shader made unreadable") {
    // Root reads any file whatever its mode (CI runs as root): there the fault cannot happen.
    if (::geteuid() == 0) {
      MESSAGE("skipped as root: permissions do not stop root from reading");
      return;
    }
    fs::permissions(f.glsl(), fs::perms::none);
    f.expectKept(f.glsl(), 0.5f, true);  // a mode change need not be a watcher event: reload now
    fs::permissions(f.glsl(), fs::perms::owner_all);
    writeFile(f.glsl(), shader("0.5"));
    f.expectRecovered(0.75f);
  }
  SUBCASE("a shader replaced by a symlink to another file of the effect, then by a broken one") {
    writeFile(f.dir / "effects/a/alt.glsl", shader("0.125"));
    fs::remove(f.glsl());
    fs::create_symlink("alt.glsl", f.glsl());
    CHECK(fx::test::waitReload(*f.hr).ok);  // a link inside the search path is a file like any
    CHECK(f.red() == doctest::Approx(0.375).epsilon(0.6 / 255).scale(1));
    fs::remove(f.glsl());
    fs::create_symlink("missing.glsl", f.glsl());
    f.expectKept(f.glsl(), 0.375f);
    fs::remove(f.glsl());
    writeFile(f.glsl(), shader("0.5"));
    f.expectRecovered(0.75f);
  }
  SUBCASE("an editor that renames the file away and writes a new one") {
    fs::rename(f.glsl(), f.dir / "effects/a/a.glsl~");
    writeFile(f.glsl(), shader("0.0625"));
    f.expectRecovered(0.3125f);
  }
  SUBCASE("a shader of 10 MB") {
    std::string big = shader("0.5");
    big.append(size_t(10) << 20, ' ');
    writeFile(f.glsl(), big);
    f.expectKept(f.glsl(), 0.5f);
    writeFile(f.glsl(), shader("0.5"));
    f.expectRecovered(0.75f);
  }
}
