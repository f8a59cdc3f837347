// HotReloader on the headless context, on copies in a temp folder: GLSL, include, effect JSON,
// chain JSON and texture edits change the next frame; broken edits keep the old pixels and
// report file:line; fixes recover; object counts stay flat over many reloads.
#include <doctest/doctest.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "engine/gl/hot_reload.h"
#include "tests/expanded_lookup.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gl/hot_reload_wait.h"
#include "tests/test_files.h"

namespace fs = std::filesystem;
using fx::test::writeFile;

namespace {

// A grey PFM (3 channels, little-endian floats), 2x2.
std::string pfm(float v) {
  std::string s = "PF\n2 2\n-1.0\n";
  for (int k = 0; k < 12; ++k) s.append(reinterpret_cast<const char*>(&v), sizeof v);
  return s;
}

std::string aGlsl(const std::string& extra) {
  return "#include \"../common/lib.glsl\"\nvec4 effect(vec2 uv, ivec2 pixel) {\n  vec4 c = "
         "fx_fetch(src, pixel);\n  return vec4(c.r + libValue()" +
         extra + ", c.gba);\n}\n";
}

// `tex`: c's texture, relative to the chain; "" keeps the effect's default.
std::string chainJson(float gain, const std::string& tex = "") {
  const std::string c =
      tex.empty() ? R"({"effect": "c"})" : R"({"effect": "c", "params": {"tex": ")" + tex + "\"}}";
  return R"({"effects": [{"effect": "a"}, {"effect": "b", "params": {"gain": )" +
         std::to_string(gain) + "}}, " + c + "]}";
}

// Three effects: a (r += libValue() from an include), b (g *= gain), c (b = a texture's value).
struct ThreeEffects {
  fs::path dir;
  fx::Image input;
  ThreeEffects() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("fx_reload_" + std::to_string(rd()));
    const fs::path fx = dir / "effects";
    writeFile(fx / "common/lib.glsl", "float libValue() { return 0.5; }\n");
    writeFile(
        fx / "a/effect.json",
        R"({"name": "a", "passes": [{"name": "p", "shader": "a.glsl", "inputs": {"src": "input"}}]})");
    writeFile(fx / "a/a.glsl", aGlsl(""));
    writeFile(fx / "b/effect.json", R"({"name": "b", "params": {"gain": {"type": "float",
  "default": 1.0, "min": 0.0, "max": 4.0}}, "passes": [{"name": "p", "shader": "b.glsl",
  "inputs": {"src": "input"}}]})");
    writeFile(fx / "b/b.glsl",
              "vec4 effect(vec2 uv, ivec2 pixel) {\n  vec4 c = fx_fetch(src, pixel);\n  return "
              "vec4(c.r, c.g * gain, c.ba);\n}\n");
    writeFile(fx / "c/effect.json", R"({"name": "c", "params": {"tex": {"type": "file",
  "default": "pattern.pfm"}}, "textures": {"tex": {"param": "tex"}}, "passes": [{"name": "p",
  "shader": "c.glsl", "inputs": {"src": "input", "tex": {"from": "texture:tex"}}}]})");
    writeFile(fx / "c/c.glsl",
              "vec4 effect(vec2 uv, ivec2 pixel) {\n  vec4 c = fx_fetch(src, pixel);\n  return "
              "vec4(c.rg, fx_sample(tex, uv).r, c.a);\n}\n");
    writeFile(fx / "c/pattern.pfm", pfm(0.125f));
    writeFile(fx / "c/pattern2.pfm", pfm(0.25f));
    writeFile(dir / "chain.json", chainJson(1.0f));
    input.width = input.height = 4;
    input.rgba.assign(4 * 4 * 4, 0.25f);
  }
  ~ThreeEffects() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  [[nodiscard]] fx::gl::RenderSettings settings() const {
    fx::gl::RenderSettings s;
    s.inputImage = input;
    s.searchPath = {(dir / "effects").string()};
    s.timers = false;
    return s;
  }
  [[nodiscard]] std::string path(const std::string& rel) const { return (dir / rel).string(); }
};

// The first pixel of a fresh frame.
std::array<float, 4> frame(fx::gl::ChainRenderer& r) {
  r.renderFrame(0.0, 1.0 / 60.0);
  auto out = r.executor().readImage(fx::graph::kOutput);
  REQUIRE_MESSAGE(out.ok(), fx::errorText(out));
  const float* p = out->pixel(0, 0);
  return {p[0], p[1], p[2], p[3]};
}

// The output is 8-bit: one step of tolerance.
doctest::Approx near(double v) { return doctest::Approx(v).epsilon(0.6 / 255).scale(1); }

const fx::FileWatchOptions kWatch{fx::WatchBackend::automatic, 15};

}  // namespace

TEST_CASE("hot reload: edits, broken edits and recovery") {
  fx::test::glContext();
  ThreeEffects f;
  fx::gl::ChainRenderer renderer;
  fx::gl::ChainFileTarget target(renderer, f.path("chain.json"), f.settings());
  fx::gl::HotReloader hr(target, kWatch);
  REQUIRE_MESSAGE(hr.load().ok(), fx::formatErrors(hr.errors()));
  auto px = frame(renderer);
  CHECK(px[0] == near(0.75));
  CHECK(px[1] == near(0.25));
  CHECK(px[2] == near(0.125));

  SUBCASE("a GLSL edit changes the next frame, compiling only its program") {
    writeFile(f.path("effects/a/a.glsl"), aGlsl(" - 0.25"));
    auto r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK(r.programCompiles == 1);
    CHECK_FALSE(r.uniformsOnly);
    CHECK(frame(renderer)[0] == near(0.5));
  }
  SUBCASE("a broken edit keeps the old pixels and reports file and line; a fix recovers") {
    writeFile(f.path("effects/a/a.glsl"),
              "vec4 effect(vec2 uv, ivec2 pixel) {\n\n  return nope;\n}\n");
    auto r = fx::test::waitReload(hr);
    CHECK_FALSE(r.ok);
    REQUIRE_FALSE(hr.errors().empty());
    const fx::Error& e = hr.errors().front();
    CHECK(fs::path(e.loc.file).filename() == "a.glsl");
    CHECK(e.loc.line == 3);
    CHECK(frame(renderer)[0] == near(0.75));
    writeFile(f.path("effects/a/a.glsl"), aGlsl(" + 0.125"));
    CHECK(fx::test::waitReload(hr).ok);
    CHECK(hr.errors().empty());
    CHECK(frame(renderer)[0] == near(0.875));
  }
  SUBCASE("an include edit recompiles its dependants only") {
    writeFile(f.path("effects/common/lib.glsl"), "float libValue() { return 0.0; }\n");
    auto r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK(r.programCompiles == 1);
    CHECK(frame(renderer)[0] == near(0.25));
  }
  SUBCASE("a new include is watched after the reload that added it") {
    writeFile(f.path("effects/common/extra.glsl"), "float extra() { return 0.125; }\n");
    writeFile(f.path("effects/a/a.glsl"),
              "#include \"../common/extra.glsl\"\n" + aGlsl(" + extra()"));
    CHECK(fx::test::waitReload(hr).ok);
    CHECK(frame(renderer)[0] == near(0.875));
    writeFile(f.path("effects/common/extra.glsl"), "float extra() { return 0.0; }\n");
    auto r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK(r.programCompiles == 1);
    CHECK(frame(renderer)[0] == near(0.75));
  }
  SUBCASE("a parameter value edit refreshes uniforms only: nothing allocated or compiled") {
    const fx::gl::ExecutorStats before = renderer.executor().stats();
    writeFile(f.path("chain.json"), chainJson(2.0f));
    auto r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK(r.uniformsOnly);
    CHECK(r.programCompiles == 0);
    CHECK(renderer.executor().stats().textureAllocations == before.textureAllocations);
    CHECK(frame(renderer)[1] == near(0.5));
    // The running chain holds the new values too: a later full prepare keeps them.
    CHECK(fx::test::findProgram(renderer.chain(), "b/p")->uniforms.front().v[0] ==
          doctest::Approx(2.0));
    writeFile(f.path("effects/b/effect.json"), R"({"name": "b", "params": {"gain": {"type": "float",
  "default": 3.0}}, "passes": [{"name": "p", "shader": "b.glsl", "inputs": {"src": "input"}}]})");
    r = fx::test::waitReload(hr);  // an effect JSON edit of a default: the override still wins
    CHECK(r.ok);
    CHECK(r.uniformsOnly);
    CHECK(frame(renderer)[1] == near(0.5));
  }
  SUBCASE("a chain JSON edit that changes the structure re-prepares") {
    writeFile(f.path("chain.json"), chainJson(1.0f, "effects/c/pattern2.pfm"));
    auto r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK_FALSE(r.uniformsOnly);
    CHECK(r.programCompiles == 0);
    CHECK(frame(renderer)[2] == near(0.25));
  }
  SUBCASE("invalid effect JSON reports file:line:col and keeps running; a fix recovers") {
    const std::string effect = f.path("effects/b/effect.json");
    writeFile(effect, "{\"name\": \"b\",\n  \"passes\": [,]}");
    CHECK_FALSE(fx::test::waitReload(hr).ok);
    REQUIRE_FALSE(hr.errors().empty());
    CHECK(fs::path(hr.errors().front().loc.file).filename() == "effect.json");
    CHECK(hr.errors().front().loc.line == 2);
    CHECK(hr.errors().front().loc.col > 0);
    CHECK(frame(renderer)[1] == near(0.25));
    writeFile(effect, R"({"name": "b", "params": {"gain": {"type": "float", "default": 1.0}},
      "passes": [{"name": "p", "shader": "b.glsl", "inputs": {"src": "input"}}]})");
    CHECK(fx::test::waitReload(hr).ok);
    CHECK(frame(renderer)[1] == near(0.25));
  }
  SUBCASE("a save by temp file and rename is seen") {
    writeFile(f.path("effects/a/a.glsl.swp"), aGlsl(" + 0.25"));
    fs::rename(f.path("effects/a/a.glsl.swp"), f.path("effects/a/a.glsl"));
    CHECK(fx::test::waitReload(hr).ok);
    CHECK(frame(renderer)[0] == near(1.0));
  }
  SUBCASE("a deleted and re-created file recovers") {
    fs::remove(f.path("effects/a/a.glsl"));
    CHECK_FALSE(fx::test::waitReload(hr).ok);
    CHECK(frame(renderer)[0] == near(0.75));
    writeFile(f.path("effects/a/a.glsl"), aGlsl(" - 0.5"));
    CHECK(fx::test::waitReload(hr).ok);
    CHECK(frame(renderer)[0] == near(0.25));
  }
  SUBCASE("a texture edit re-uploads; a half-written one keeps the old texture") {
    writeFile(f.path("effects/c/pattern.pfm"), pfm(0.375f));
    auto r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK_FALSE(r.uniformsOnly);  // only a prepare uploads it
    CHECK(r.programCompiles == 0);
    CHECK(frame(renderer)[2] == near(0.375));
    writeFile(f.path("effects/c/pattern.pfm"), pfm(0.5f).substr(0, 20));
    CHECK_FALSE(fx::test::waitReload(hr).ok);
    CHECK(hr.errors().front().message.find("truncated") != std::string::npos);
    CHECK(frame(renderer)[2] == near(0.375));
    writeFile(f.path("effects/c/pattern.pfm"), pfm(0.5f));
    CHECK(fx::test::waitReload(hr).ok);
    CHECK(frame(renderer)[2] == near(0.5));
  }
}

TEST_CASE("hot reload: a chain broken at start loads once fixed") {
  fx::test::glContext();
  ThreeEffects f;
  writeFile(f.path("chain.json"), "{\"effects\": [\n  {\"effect\": }]}");
  fx::gl::ChainRenderer renderer;
  fx::gl::ChainFileTarget target(renderer, f.path("chain.json"), f.settings());
  fx::gl::HotReloader hr(target, kWatch);
  CHECK_FALSE(hr.load().ok());
  CHECK_FALSE(hr.running());
  CHECK(hr.errors().front().loc.line == 2);
  writeFile(f.path("chain.json"), chainJson(1.0f));
  CHECK(fx::test::waitReload(hr).ok);
  CHECK(hr.running());
  CHECK(frame(renderer)[0] == near(0.75));
}

TEST_CASE("hot reload: object counts stay flat over 200 reload cycles") {
  fx::test::glContext();
  ThreeEffects f;
  fx::gl::ChainRenderer renderer;
  fx::gl::ChainFileTarget target(renderer, f.path("chain.json"), f.settings());
  fx::gl::HotReloader hr(target, kWatch);
  REQUIRE(hr.load().ok());
  const std::string a = f.path("effects/a/a.glsl"), tex = f.path("effects/c/pattern.pfm");
  fx::gl::ExecutorStats first;
  for (int k = 0; k < 200; ++k) {
    // Alternate two shader versions and two texture contents; every 10th cycle is broken.
    const bool broken = k % 10 == 9;
    writeFile(a, broken ? std::string("vec4 effect(vec2 uv, ivec2 pixel) { return x; }\n")
                        : aGlsl(k % 2 ? " + 0.125" : ""));
    if (k % 4 == 0) writeFile(tex, pfm(k % 8 ? 0.25f : 0.125f));
    // Switching c's texture between two files: the one left behind must be freed.
    writeFile(f.path("chain.json"),
              chainJson(k % 2 ? 2.0f : 1.0f, k % 4 < 2 ? "" : "effects/c/pattern2.pfm"));
    std::vector<std::string> changed = {a, f.path("chain.json")};
    if (k % 4 == 0) changed.push_back(tex);
    auto r = hr.reload(changed);
    CHECK(r.ok == !broken);
    (void)frame(renderer);
    if (k == 0) first = renderer.executor().stats();
  }
  const fx::gl::ExecutorStats last = renderer.executor().stats();
  CHECK(last.textures == first.textures);
  CHECK(last.programs == first.programs);
  CHECK(last.framebuffers == first.framebuffers);
  CHECK(last.samplers == first.samplers);
  CHECK(frame(renderer)[0] == near(0.75));  // cycle 199 is broken: 198's shader runs
}

TEST_CASE("hot reload: the chain's input image is its source: watched, and a change loads it") {
  fx::test::glContext();
  ThreeEffects f;
  writeFile(f.path("in.pfm"), pfm(0.25f));
  writeFile(f.path("chain.json"), R"({"input": "in.pfm", "effects": [{"effect": "b"}]})");
  fx::gl::RenderSettings settings = f.settings();
  settings.inputImage = {};  // the chain's "input", read from disk
  fx::gl::ChainRenderer renderer;
  fx::gl::ChainFileTarget target(renderer, f.path("chain.json"), settings);
  fx::gl::HotReloader hr(target, kWatch);
  REQUIRE_MESSAGE(hr.load().ok(), fx::formatErrors(hr.errors()));
  CHECK(renderer.width() == 2);  // the image's size
  REQUIRE(renderer.sourceFiles().size() == 1);
  CHECK(fx::FileWatcher::normalize(renderer.sourceFiles()[0]) ==
        fx::FileWatcher::normalize(f.path("in.pfm")));
  CHECK(frame(renderer)[1] == near(0.25));
  writeFile(f.path("in.pfm"), pfm(0.5f));
  auto r = fx::test::waitReload(hr);
  CHECK(r.ok);
  CHECK_FALSE(r.uniformsOnly);
  CHECK(frame(renderer)[1] == near(0.5));
}

TEST_CASE("hot reload: a chain held in memory renders, and its errors name the path it is given") {
  fx::test::glContext();
  ThreeEffects f;
  const std::string path = f.path("edited.json");  // never written
  fx::gl::ChainRenderer renderer;
  fx::gl::ChainFileTarget good(renderer, fx::effect::ChainSource::text(chainJson(2.0f), path),
                               f.settings());
  fx::gl::HotReloader hr(good, kWatch);
  REQUIRE_MESSAGE(hr.load().ok(), fx::formatErrors(hr.errors()));
  CHECK(frame(renderer)[1] == near(0.5));
  fx::gl::ChainFileTarget broken(
      renderer,
      fx::effect::ChainSource::text("{\"effects\": [\n  {\"effect\": \"a\"},\n  {}]}", path),
      f.settings());
  fx::gl::HotReloader again(broken, kWatch);
  CHECK_FALSE(again.load().ok());
  REQUIRE_FALSE(again.errors().empty());
  CHECK(again.errors().front().loc.file == path);
  CHECK(again.errors().front().loc.line == 3);
  CHECK(frame(renderer)[1] == near(0.5));  // the good chain keeps running
  CHECK_FALSE(fs::exists(path));
}
