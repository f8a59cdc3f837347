// The Timing panel's rows (app/entry_costs.h) on a real chain: one row per entry with its passes'
// times summed and its quality settings' values, one row for a fused group (named after all its
// entries), the scene pass apart.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "app/entry_costs.h"
#include "app/viewer_apply.h"
#include "tests/gl/gl_test_context.h"

namespace fs = std::filesystem;

TEST_CASE("entry costs: rows per entry with quality settings, a fused group, the scene apart") {
  fx::test::glContext();
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("fx_entry_costs_" + std::to_string(rd()));
  fs::create_directories(dir);
  const fs::path chain = dir / "chain.json";
  std::ofstream(chain) << R"({"scene": ")" << FXGRAPH_SOURCE_DIR
                       << R"(/assets/scenes/default.gltf", "effects": [
      {"effect": "gaussian_blur"}, {"effect": "chromatic_aberration", "params": {"samples": 5}},
      {"effect": "fxaa"}, {"effect": "negative"}, {"effect": "tonemap"}]})";

  fx::viewer::ViewerState s({std::string(FXGRAPH_SOURCE_DIR) + "/effects"});
  s.chainPath = chain.string();
  s.settings.render.width = 96;
  s.settings.render.height = 64;
  s.settings.render.timers = false;
  fx::viewer::ViewerReload target(s);
  fx::gl::HotReloader hr(target, {fx::WatchBackend::automatic, 15});
  REQUIRE_MESSAGE(hr.load().ok(), fx::formatErrors(hr.errors()));
  s.renderer.renderFrame(0.0, 1.0 / 60.0);

  // Pass k took k + 1 ms, so every row's sum says which passes it holds.
  const fx::gl::Executor& ex = s.renderer.executor();
  fx::viewer::TimingHistory timing;
  double total = 0;
  for (size_t k = 0; k < ex.passes().size(); ++k) {
    timing.addPass(ex.passes()[k].name, double(k + 1));
    total += double(k + 1);
  }
  const auto rows = fx::viewer::entryCosts(s.model, s.renderer.chain().chain(), ex, timing);
  // The pointwise negative and tonemap fuse into the fxaa pass before them.
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].label == "scene");
  CHECK(rows[0].instances.empty());
  CHECK(rows[1].label == "gaussian_blur");
  CHECK(rows[1].passes == 2);
  CHECK(rows[1].ms == doctest::Approx(2.0 + 3.0));
  CHECK(rows[2].label == "chromatic_aberration");
  CHECK(rows[2].quality == "samples 5");
  CHECK(rows[2].ms == doctest::Approx(4.0));
  CHECK(rows[3].label == "fxaa + negative + tonemap (fused)");
  // tonemap's quality settings are its curve and LUT size (analytic: no LUT pass, so it fuses).
  CHECK(rows[3].quality == "fxaa: search_steps 8; tonemap: curve analytic, lut_size 1024");
  CHECK(rows[3].passes == 1);
  double sum = 0;
  int passes = 0;
  for (const auto& r : rows) sum += r.ms, passes += r.passes;
  CHECK(sum == doctest::Approx(total));
  CHECK(passes == int(ex.passes().size()));
  CHECK(fx::viewer::qualitySummary(s.model, 1) == "samples 5");
  fs::remove_all(dir);
}
