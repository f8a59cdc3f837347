// The viewer's reload target on the headless context (no window): edits to the chain model go
// through the HotReloader; value edits refresh uniforms only, structural ones re-prepare; the
// chain file on disk, broken and fixed, replaces the model or keeps it with its errors. The
// renderer reads the model from memory, through no temporary file, and its errors and warnings
// name the user's file at the user's lines, also after entries moved.
#include <doctest/doctest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "app/viewer_apply.h"
#include "engine/effect/library.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gl/hot_reload_wait.h"

namespace fs = std::filesystem;
using fx::viewer::ViewerReload;

namespace {

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string chainJson(double intensity, int levels) {
  return R"({"scene": ")" + std::string(FXGRAPH_SOURCE_DIR) +
         R"(/assets/scenes/default.gltf", "effects": [{"effect": "bloom", "params": {"intensity": )" +
         std::to_string(intensity) + R"(, "levels": )" + std::to_string(levels) +
         R"(}}, {"effect": "tonemap"}]})";
}

// What the viewer wrote to a temporary file before it rendered from memory.
fs::path oldTempCopy() {
  return fs::temp_directory_path() / ("fxgraph-viewer-" + std::to_string(::getpid()) + ".json");
}

}  // namespace

TEST_CASE("viewer reload: model edits, the chain file on disk, errors with the user's path") {
  fx::test::glContext();
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("fx_viewer_reload_" + std::to_string(rd()));
  fs::create_directories(dir);
  const fs::path chain = dir / "chain.json";
  write(chain, chainJson(0.35, 5));

  fx::viewer::ViewerState s({std::string(FXGRAPH_SOURCE_DIR) + "/effects"});
  s.chainPath = chain.string();
  s.settings.render.width = 160;
  s.settings.render.height = 90;
  s.settings.render.timers = false;
  ViewerReload target(s);
  fx::gl::HotReloader hr(target, {fx::WatchBackend::automatic, 15});
  s.reloader = &hr;
  REQUIRE_MESSAGE(hr.load().ok(), fx::formatErrors(hr.errors()));
  REQUIRE(s.model.size() == 2);
  REQUIRE(s.renderer.sceneRenderer() != nullptr);
  s.renderer.renderFrame(0.0, 1.0 / 60.0);

  fx::effect::ParamValue v;
  SUBCASE("a value edit refreshes uniforms; a repeat count or an area re-prepares") {
    v.v[0] = 0.9;
    REQUIRE(s.model.setParam(0, "intensity", v));
    auto r = hr.reloadNow();
    CHECK(r.ok);
    CHECK(r.uniformsOnly);
    // The status line names the user's chain file, not a copy.
    fx::viewer::reported(s, target, r, 1.5, "edit");
    CHECK(s.status == "chain.json, edit: applied in 1.5 ms (uniforms only)");
    v.v[0] = 3;
    REQUIRE(s.model.setParam(0, "levels", v));
    r = hr.reloadNow();
    CHECK(r.ok);
    CHECK_FALSE(r.uniformsOnly);
    CHECK(s.renderer.plan().findPass("bloom/down[3]") < 0);
    REQUIRE(s.model.setArea(0, {}));
    r = hr.reloadNow();
    CHECK(r.ok);
    CHECK_FALSE(r.uniformsOnly);
    CHECK(s.renderer.chain().chain().regions.size() == 1);
    s.renderer.renderFrame(0.0, 1.0 / 60.0);
  }
  SUBCASE("a broken chain file keeps the model and names the chain; a good one replaces it") {
    write(chain, "{\"effects\": [\n  {\"effect\": }]}");
    auto r = fx::test::waitReload(hr);
    CHECK_FALSE(r.ok);
    REQUIRE_FALSE(hr.errors().empty());
    CHECK(hr.errors().front().loc.file == chain.string());
    CHECK(hr.errors().front().loc.line == 2);
    CHECK(s.model.size() == 2);
    write(chain, chainJson(0.35, 4));
    r = fx::test::waitReload(hr);
    CHECK(r.ok);
    CHECK(hr.errors().empty());
    CHECK(s.model.param(0, "levels")->v[0] == 4);
  }
  SUBCASE("an error in the model's chain names the user's file, not a temp copy") {
    REQUIRE(s.model.setMask(1, "no_such_mask"));
    auto r = hr.reloadNow();
    CHECK_FALSE(r.ok);
    REQUIRE_FALSE(hr.errors().empty());
    CHECK(hr.errors().front().loc.file == chain.string());
    CHECK(hr.errors().front().str().find("fxgraph-viewer-") == std::string::npos);
    REQUIRE(s.model.setMask(1, ""));
    CHECK(hr.reloadNow().ok);
  }
  SUBCASE("errors and warnings of an edited model are at the user's lines") {
    write(chain, "{\"scene\": \"" + std::string(FXGRAPH_SOURCE_DIR) +
                     "/assets/scenes/default.gltf\",\n"
                     "  \"effects\": [\n"
                     "    {\"effect\": \"bloom\",\n"
                     "     \"params\": {\"intensity\": 0.35}},\n"
                     "    {\"effect\": \"tonemap\"}\n"
                     "  ]}\n");
    target.next(ViewerReload::Next::disk);
    REQUIRE_MESSAGE(hr.reloadNow().ok, fx::formatErrors(hr.errors()));
    REQUIRE(s.model.move(1, 0));  // tonemap (line 5) first, bloom (lines 3-4) second
    v.v[0] = 50.0;                // out of range: clamped, with a warning
    REQUIRE(s.model.setParam(1, "intensity", v));
    auto r = hr.reloadNow();
    REQUIRE_MESSAGE(r.ok, fx::formatErrors(hr.errors()));
    REQUIRE(target.warnings().size() == 1);
    CHECK(target.warnings()[0].loc.file == chain.string());
    CHECK(target.warnings()[0].loc.line == 4);  // the intensity value in the user's file
    REQUIRE(s.model.setMask(0, "no_such_mask"));
    r = hr.reloadNow();
    CHECK_FALSE(r.ok);
    REQUIRE_FALSE(hr.errors().empty());
    CHECK(hr.errors().front().loc.file == chain.string());
    CHECK(hr.errors().front().loc.line == 5);  // tonemap's entry: the file has no "mask" yet
  }
  // Nothing was written beside the user's file or to the temp folder.
  CHECK_FALSE(fs::exists(oldTempCopy()));
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    CHECK(e.path().filename() == "chain.json");
  fs::remove_all(dir);
}
