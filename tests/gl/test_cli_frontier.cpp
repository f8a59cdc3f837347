// `fxgraph frontier` on llvmpipe (docs/speed-vs-error.md): errors read back from the GPU against
// a self-reference and an image reference, the Pareto front, and the spec's errors at their
// locations. Times are CPU wall times here and are never asserted.
#include <doctest/doctest.h>

#ifdef FXGRAPH_CLI

#include <cmath>
#include <nlohmann/json.hpp>

#include "tests/cli_runner.h"

namespace {

using namespace fx::test;  // fxgraph(), contains(), writeScratch(), kRepo

// A spec around an inline chain of one blur; `settings` and `reference` are JSON text.
std::string spec(const std::string& name, const std::string& outputFormat,
                 const std::string& settings, const std::string& reference,
                 const std::string& extra = "") {
  return writeScratch(
      name, R"({"chain": {"effects": [{"effect": "gaussian_blur", "params": {"sigma": 1.5}}],
            "output_format": ")" +
                outputFormat +
                R"("},
 "size": [24, 17], "input": {"noise": [0, 1]},)" +
                extra + R"(
 "reference": )" +
                reference + R"(,
 "settings": )" +
                settings + "}\n");
}

nlohmann::json run(const std::string& specPath, const std::string& args = "") {
  auto r = fxgraph("frontier '" + specPath + "' --frames 2 --json " + args);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  return nlohmann::json::parse(r.out);
}

const nlohmann::json& row(const nlohmann::json& j, const std::string& label) {
  for (const nlohmann::json& s : j["settings"])
    if (s["label"] == label) return s;
  FAIL("no row " << label);
  static nlohmann::json none;
  return none;
}

}  // namespace

TEST_CASE("frontier: a setting identical to the self-reference has no error; others have some") {
  const std::string path = spec("self.json", "rgba32f",
                                R"([{"label": "fp32", "precision": "fp32"},
               {"label": "fp16"},
               {"label": "wider", "precision": "fp32", "params": {"gaussian_blur": {"sigma": 2.5}}},
               {"label": "fragment", "precision": "fp32", "mode": "fragment"}])",
                                R"({"setting": "fp32"})", R"( "default": "fp16",)");
  const nlohmann::json j = run(path);
  CHECK(j["size"] == nlohmann::json::array({24, 17}));
  CHECK(contains(j["reference"].get<std::string>(), "self-reference: 'fp32' in fp32"));
  // The reference is this setting rendered the same way: bit for bit the same output.
  const nlohmann::json& same = row(j, "fp32");
  CHECK(same["reference"] == true);
  CHECK(same["max_abs"] == 0.0);
  CHECK(same["psnr_db"].is_null());  // +inf: JSON has none
  CHECK(same["max_steps"] == 0);
  // Nothing is more accurate than an exact match, so whatever the times say, the fastest of
  // the exact settings (fragment passes may match bit for bit too) is on the front.
  const nlohmann::json* fastestExact = nullptr;
  for (const nlohmann::json& s : j["settings"])
    if (s["max_abs"] == 0.0 && (!fastestExact || s["total_ms"] < (*fastestExact)["total_ms"]))
      fastestExact = &s;
  REQUIRE(fastestExact);
  CHECK((*fastestExact)["pareto"] == true);
  // fp16 intermediates: off by at most a few half-float steps of values below 1.
  const nlohmann::json& half = row(j, "fp16");
  CHECK(half["default"] == true);
  CHECK(half["max_abs"].get<double>() > 0);
  CHECK(half["max_abs"].get<double>() < 4.0 / 2048);
  // A wider kernel is a different image: far more error than rounding.
  const nlohmann::json& wider = row(j, "wider");
  CHECK(wider["max_abs"].get<double>() > 0.02);
  CHECK(wider["ssim"].get<double>() < 0.999);
  // Fragment and compute passes of the same program agree to float rounding.
  CHECK(row(j, "fragment")["max_abs"].get<double>() < 1e-5);
}

TEST_CASE("frontier: an image reference written by render, and its size checked") {
  const std::string chain = writeScratch(
      "blur_chain.json",
      R"({"effects": [{"effect": "gaussian_blur", "params": {"sigma": 1.5}}], "output_format": "rgba32f",
 "input": ")" +
          kRepo + R"(/assets/images/input_small.png"})");
  const std::string ref = (fx::test::scratchDir() / "blur_ref.pfm").string();
  auto r =
      fxgraph("render '" + chain + "' --size 20x12 --precision fp32 --out-float '" + ref + "'");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const std::string path =
      writeScratch("image_ref.json", R"({"chain": "blur_chain.json", "input": ")" + kRepo +
                                         R"(/assets/images/input_small.png", "size": [20, 12],
 "reference": {"image": "blur_ref.pfm", "name": "the chain rendered by fxgraph render"},
 "settings": [{"label": "fp32", "precision": "fp32"}, {"label": "fp16"}]})");
  const nlohmann::json j = run(path);
  CHECK(contains(j["reference"].get<std::string>(), "the chain rendered by fxgraph render"));
  CHECK(row(j, "fp32")["max_abs"] == 0.0);
  CHECK(row(j, "fp16")["max_abs"].get<double>() > 0);
  // Another size cannot be compared with that file.
  auto wrong = fxgraph("frontier '" + path + "' --size 21x12 --frames 1");
  CHECK(wrong.code == 1);
  CHECK(contains(wrong.err,
                 "blur_ref.pfm: error: the reference is 20x12, the settings render 21x12"));
}

TEST_CASE("frontier: the table marks the front, the default and the reference") {
  const std::string path = spec("table.json", "rgba16f",
                                R"([{"label": "exact", "precision": "fp32"}, {"label": "half"}])",
                                R"({"setting": "exact"})", R"( "default": "half",)");
  auto r = fxgraph("frontier '" + path + "' --frames 1");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(contains(r.out, "reference: self-reference: 'exact' in fp32; front by rmse"));
  CHECK(contains(r.out, "reference in fp32"));
  CHECK(contains(r.out, "default"));
}

TEST_CASE("frontier: spec errors name the file, line and column") {
  SUBCASE("a reference that names no setting") {
    const std::string path =
        spec("bad_ref.json", "rgba16f", R"([{"label": "a"}])", R"({"setting": "b"})");
    auto r = fxgraph("frontier '" + path + "'");
    CHECK(r.code == 1);
    CHECK(contains(r.err, "bad_ref.json:4:27: error: no setting is labelled 'b'"));
  }
  SUBCASE("params of an entry the chain does not have") {
    const std::string path =
        spec("bad_entry.json", "rgba16f", R"([{"label": "a", "params": {"bloom": {"levels": 2}}}])",
             R"({"setting": "a"})");
    auto r = fxgraph("frontier '" + path + "'");
    CHECK(r.code == 1);
    CHECK(contains(r.err,
                   "bad_entry.json:5:15: error: setting 'a' sets params of 'bloom', which "
                   "is no entry of the chain"));
  }
  SUBCASE("two settings with one label, and an unknown key") {
    const std::string path =
        spec("bad_dup.json", "rgba16f", R"([{"label": "a"}, {"label": "a", "tiles": false}])",
             R"({"setting": "a"})");
    auto r = fxgraph("frontier '" + path + "'");
    CHECK(r.code == 1);
    CHECK(contains(r.err, "a second setting is labelled 'a'"));
    CHECK(contains(r.err, "unknown key 'tiles'"));
  }
  SUBCASE("no settings") {
    const std::string path = spec("bad_none.json", "rgba16f", "[]", R"({"setting": "a"})");
    auto r = fxgraph("frontier '" + path + "'");
    CHECK(r.code == 1);
    CHECK(contains(r.err, "a frontier spec needs a list of settings"));
  }
}

TEST_CASE("frontier: every spec of assets/frontier reads and runs at a small size") {
  for (const char* name : {"gaussian_blur", "bloom", "post_default_precision",
                           "chromatic_aberration", "depth_of_field", "motion_blur", "fxaa", "ssao",
                           "lens_stars", "tonemap", "tonemap_agx", "kuwahara"}) {
    CAPTURE(name);
    const std::string path = kRepo + "/assets/frontier/" + name + ".json";
    auto r = fxgraph("frontier '" + path + "' --size 32x18 --frames 1 --json");
    REQUIRE_MESSAGE(r.code == 0, r.err);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    int defaults = 0, references = 0;
    for (const nlohmann::json& s : j["settings"]) {
      defaults += s["default"].get<bool>();
      references += s["reference"].get<bool>();
      CHECK(s["non_finite"] == 0);
    }
    CHECK(defaults == 1);
    CHECK(references == 1);
  }
}

#endif  // FXGRAPH_CLI
