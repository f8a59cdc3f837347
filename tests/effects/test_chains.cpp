// Chains of the colour effects against the composition of their references: three orders of
// negative, color_grade and tint_gradient, one effect twice in a chain, and the default chain.
#include <algorithm>
#include <filesystem>

#include "engine/effect/cube_lut.h"
#include "tests/effects/color_test_util.h"
#include "tests/expanded_lookup.h"
#include "tests/reference/color_grade.h"
#include "tests/reference/tint.h"

namespace {

using fx::effect::PassMode;
using fx::ref::Rgb;
using fx::test::RenderResult;

fx::effect::ExpandOptions fp32() {
  fx::effect::ExpandOptions o;
  o.fp32 = true;
  return o;
}

// One pixel through a stage; `err` accumulates the tolerance of the stages run so far.
struct Stage {
  std::string json;  // the chain entry
  std::function<Rgb(const Rgb&, int x, int glY, double* err)> apply;
};

// Every stage's reference. Parameters are float-exact in JSON (the GPU sees the same values).
struct ChainStages {
  fx::effect::CubeLut warm = fx::test::loadLut(fx::test::repoPath("assets/luts/warm_33.cube"));
  int width = 0, height = 0;

  Stage negative(double amount, const std::string& name = "") const {
    return {R"({"effect": "negative", )" + (name.empty() ? "" : "\"name\": \"" + name + "\", ") +
                R"("params": {"amount": )" + std::to_string(amount) + "}}",
            [amount](const Rgb& c, int, int, double* err) {
              Rgb o;
              for (size_t i = 0; i < 3; ++i) o[i] = c[i] + (1.0 - c[i] - c[i]) * amount;
              *err += 4e-7;  // one mix in fp32 of values ~1; errors pass through unchanged
              return o;
            }};
  }

  Stage grade() const {
    fx::ref::ColorGradeParams p{&warm, true, 0.75, 1.125, 0.25, 1.25, 15.0, {1.0, 0.9375, 0.875}};
    return {R"({"effect": "color_grade", "params": {"lut": ")" +
                fx::test::repoPath("assets/luts/warm_33.cube") +
                R"(", "lut_strength": 0.75, "contrast": 1.125, "brightness": 0.25,
                "saturation": 1.25, "hue_shift": 15, "balance": [1.0, 0.9375, 0.875]}})",
            [p](const Rgb& c, int, int, double* err) {
              const float px[3] = {float(c[0]), float(c[1]), float(c[2])};
              double scale = 0;
              const Rgb o = fx::ref::colorGrade(p, px, &scale);
              // Incoming error, amplified by at most ~3 (contrast, saturation, the LUT's slopes);
              // fp32 of the pixel's scale; the LUT filter bound of warm_33 (3.1e-4, see
              // test_color_grade.cpp) through the EOTF's slope (<= 2.4/1.055) and the strength.
              *err = 3.0 * *err + 1e-5 * std::max(scale, 0.1) + 2.4 / 1.055 * 3.1e-4 * 0.75;
              return o;
            }};
  }

  Stage tint(const fx::ref::TintParams& p, const std::string& name = "") const {
    std::ostringstream s;
    s << R"({"effect": "tint_gradient", )" << (name.empty() ? "" : "\"name\": \"" + name + "\", ")
      << R"("params": {"color_a": [)" << p.colorA[0] << ", " << p.colorA[1] << ", " << p.colorA[2]
      << R"(], "color_b": [)" << p.colorB[0] << ", " << p.colorB[1] << ", " << p.colorB[2]
      << R"(], "hue_speed": )" << p.hueSpeed << R"(, "angle": )" << p.angle << R"(, "amount": )"
      << p.amount << "}}";
    const int w = width, h = height;
    return {s.str(), [p, w, h](const Rgb& c, int x, int glY, double* err) {
              const Rgb f = fx::ref::tintAt(p, x, glY, w, h, 0.0);  // frame 0: fx_time = 0
              Rgb o;
              for (size_t i = 0; i < 3; ++i) o[i] = c[i] * f[i];
              // The factor is in [0, 1]: errors shrink; its own fp32 error is ~1e-6 relative.
              *err += 2e-6 * std::max({std::abs(o[0]), std::abs(o[1]), std::abs(o[2]), 0.1});
              return o;
            }};
  }
};

std::string chainJson(const std::vector<Stage>& stages) {
  std::string s = R"({"output_format": "rgba32f", "effects": [)";
  for (size_t k = 0; k < stages.size(); ++k) s += (k ? ", " : "") + stages[k].json;
  return s + "]}";
}

// Renders the chain and compares with the composed references; returns the worst error in
// units of the propagated tolerance.
double checkChain(const std::vector<Stage>& stages, const fx::Image& input, fx::Image* out) {
  auto chain = fx::test::chainFromText(chainJson(stages), fp32());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  double worst = 0;
  fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
    // The composed references at (x, y), channel c, and in *err their propagated tolerance.
    auto composed = [&](int x, int y, int c, double* err) {
      const float* px = r.input.pixel(x, y);
      Rgb v = {px[0], px[1], px[2]};
      *err = 0;
      for (const Stage& s : stages) v = s.apply(v, x, input.height - 1 - y, err);
      return v[size_t(c)];
    };
    const auto w = fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
      double err = 0;
      *ref = composed(x, y, c, &err);
      return std::abs(g - *ref) / err;
    });
    CHECK_MESSAGE(w.err <= 1.0, w.str());
    worst = std::max(worst, w.err);
    // llvmpipe filters the LUT with fp32 weights, so there the chain must also be fp32-exact:
    // each stage meets 1e-5 relative to max(|ref|, 0.1) alone (measured <= 1e-6), and a later
    // color_grade amplifies earlier errors up to ~3x (measured worst 5.5e-6): 2e-5.
    if (fx::test::isLlvmpipe()) {
      const auto t =
          fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
            double err = 0;
            *ref = composed(x, y, c, &err);
            return std::abs(g - *ref) / std::max(std::abs(*ref), 0.1);
          });
      CHECK_MESSAGE(t.err <= 2e-5, t.str());
    }
    // Alpha passes through every stage unchanged.
    for (int y = 0; y < input.height; ++y)
      for (int x = 0; x < input.width; ++x)
        CHECK(r.output.pixel(x, y)[3] == r.input.pixel(x, y)[3]);
    if (out) *out = r.output;
  });
  return worst;
}

// An effect used twice: each instance has its own program (`first`, `second`), and the chain
// matches the composition of its stages.
void checkTwice(const std::vector<Stage>& stages, const fx::Image& input, const char* first,
                const char* second) {
  auto chain = fx::test::chainFromText(chainJson(stages), fp32());
  REQUIRE(chain.ok());
  CHECK(fx::test::findProgram(chain.value(), first) != nullptr);
  CHECK(fx::test::findProgram(chain.value(), second) != nullptr);
  MESSAGE(first << " and " << second << ": " << checkChain(stages, input, nullptr));
}

}  // namespace

TEST_CASE("chains: negative, color_grade and tint_gradient in three orders match the composition") {
  const fx::Image input = fx::test::noiseImage(72, 40, 41, 0.0f, 1.2f);
  ChainStages s;
  s.width = input.width;
  s.height = input.height;
  const fx::ref::TintParams tint{{1.0, 0.75, 0.5}, {0.5, 0.75, 1.0}, 30.0, 30.0, 0.75};
  const std::vector<std::vector<Stage>> orders = {
      {s.negative(0.75), s.grade(), s.tint(tint)},
      {s.grade(), s.tint(tint), s.negative(0.75)},
      {s.tint(tint), s.negative(0.75), s.grade()},
  };
  std::vector<fx::Image> outputs;
  for (size_t k = 0; k < orders.size(); ++k) {
    CAPTURE(k);
    fx::Image out;
    const double worst = checkChain(orders[k], input, &out);
    MESSAGE("order " << k << ": worst error " << worst << " of the propagated tolerance");
    outputs.push_back(out);
  }
  // The orders really differ (the effects do not commute), so each test saw its own order.
  for (size_t a = 0; a < outputs.size(); ++a)
    for (size_t b = a + 1; b < outputs.size(); ++b) {
      double diff = 0;
      for (size_t k = 0; k < outputs[a].rgba.size(); ++k)
        diff = std::max(diff, double(std::abs(outputs[a].rgba[k] - outputs[b].rgba[k])));
      CHECK(diff > 0.05);
    }
}

TEST_CASE("chains: the same effect twice (negative and negative#2, tint twice, two LUTs)") {
  const fx::Image input = fx::test::noiseImage(45, 31, 42, -0.5f, 1.5f);
  ChainStages s;
  s.width = input.width;
  s.height = input.height;
  SUBCASE("negative twice") {
    checkTwice({s.negative(0.75), s.negative(0.3125)}, input, "negative/invert",
               "negative#2/invert");
  }
  SUBCASE("named instances and tint twice with other colours") {
    checkTwice(
        {s.tint({{1.0, 0.5, 0.25}, {0.25, 0.5, 1.0}, 0.0, 0.0, 1.0}, "warm"), s.negative(0.5),
         s.tint({{0.5, 0.5, 0.5}, {0.75, 1.0, 0.25}, 0.0, 90.0, 0.5}, "warm")},
        input, "warm/tint", "warm#2/tint");
  }
  SUBCASE("color_grade twice with different LUTs and domains") {
    // One shader source, so one program for both passes: each pass must still get its own LUT
    // and its own DOMAIN_MIN/MAX uniforms.
    const float dmin[3] = {-1.0f, -1.0f, -1.0f}, dmax[3] = {2.0f, 2.0f, 2.0f};
    const std::string other =
        fx::test::writeCube("chain_square", 5, dmin, dmax, [](double r, double g, double b) {
          return std::array<double, 3>{0.5 * r * r, g, 1.0 - 0.25 * b};
        });
    const fx::effect::CubeLut lutA =
        fx::test::loadLut(fx::test::repoPath("assets/luts/warm_33.cube"));
    const fx::effect::CubeLut lutB = fx::test::loadLut(other);
    const fx::ref::ColorGradeParams a{&lutA, false, 1.0, 1.0, 0.0, 1.0, 0.0, {1, 1, 1}};
    const fx::ref::ColorGradeParams b{&lutB, false, 1.0, 1.0, 0.0, 1.0, 0.0, {1, 1, 1}};
    auto chain = fx::test::chainFromText(
        R"({"output_format": "rgba32f", "effects": [
          {"effect": "color_grade", "params": {"lut": ")" +
            fx::test::repoPath("assets/luts/warm_33.cube") + R"(", "lut_space": "linear"}},
          {"effect": "color_grade", "params": {"lut": ")" +
            other + R"(", "lut_space": "linear"}}]})",
        fp32());
    REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
    fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
      // Filter bounds (test_color_grade.cpp's derivation): warm_33's ~3.1e-4 per channel,
      // carried by the second LUT's slopes (d(0.5 r^2)/dr <= 2, 1 along g, 0.25 along b), plus
      // the second LUT's own 2^-7 times its largest lattice step (0.5 * (2^2 - 1.25^2) = 1.22,
      // along r), rounded up to 3 * 1.125 * 2^-7.
      auto graded = [&](int x, int y, int c) {  // LUT a, then LUT b
        const Rgb mid = fx::ref::colorGrade(a, r.input.pixel(x, y));
        const float midf[3] = {float(mid[0]), float(mid[1]), float(mid[2])};
        return fx::ref::colorGrade(b, midf)[size_t(c)];
      };
      const auto w =
          fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
            *ref = graded(x, y, c);
            return std::abs(g - *ref) / (2.0 * 3.1e-4 + 3.0 * std::ldexp(1.125, -7) + 1e-5);
          });
      CHECK_MESSAGE(w.err <= 1.0, w.str());
      if (fx::test::isLlvmpipe()) {  // fp32 filter weights there: fp32 accuracy
        const auto t =
            fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
              *ref = graded(x, y, c);
              return std::abs(g - *ref) / std::max(std::abs(*ref), 0.1);
            });
        CHECK_MESSAGE(t.err <= 1e-5, t.str());
        MESSAGE("two LUTs (llvmpipe): " << t.str());
      }
    });
  }
}

TEST_CASE("chains: the default chain expands: scene effects, then bloom, grade, tint, tonemap") {
  // scene -> ssao -> depth_of_field -> motion_blur -> bloom -> grade (and tint) -> tonemap; its
  // rendering on the default scene is tests/scene_gl/test_default_scene.cpp (it reads depth,
  // normals and velocity, which an input image does not have).
  const std::string path = fx::test::repoPath("assets/chains/default.json");
  auto chain = fx::effect::loadAndExpandChain(path, {fx::test::repoPath("effects")});
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  CHECK(chain->warnings.empty());
  CHECK(std::filesystem::path(chain->inputImage).lexically_normal() ==
        std::filesystem::path(fx::test::repoPath("assets/images/input.hdr")).lexically_normal());
  // The graph's passes in order, a fused pass ("bloom/combine+color_grade/grade+...") split into
  // the passes it runs.
  std::vector<std::string> order;
  for (const auto& pass : chain->graph.passes)
    for (size_t at = 0, plus = 0; plus != std::string::npos; at = plus + 1) {
      plus = pass.name.find('+', at);
      order.push_back(pass.name.substr(at, plus == std::string::npos ? plus : plus - at));
    }
  const char* expected[] = {"ssao/gtao",
                            "ssao/apply",
                            "depth_of_field/prefilter",
                            "depth_of_field/composite",
                            "motion_blur/pack",
                            "motion_blur/gather",
                            "bloom/extract",
                            "color_grade/grade",
                            "tint_gradient/tint",
                            "tonemap/tonemap"};
  size_t at = 0;
  for (const char* pass : expected) {
    CHECK_MESSAGE(fx::test::findProgram(chain.value(), pass) != nullptr, pass);
    const auto it = std::find(order.begin() + long(at), order.end(), pass);
    CHECK_MESSAGE(it != order.end(), std::string(pass));  // missing or out of order
    if (it != order.end()) at = size_t(it - order.begin());
  }
}

TEST_CASE("chains: the post-processing chain expands, and renders its input image in both modes") {
  // assets/chains/bench/post_default.json: the default chain before the scene-buffer effects
  // (bloom, grade, tint, tonemap), which needs no scene buffer and so renders an input image.
  const std::string path = fx::test::repoPath("assets/chains/bench/post_default.json");
  auto chain = fx::effect::loadAndExpandChain(path, {fx::test::repoPath("effects")});
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  CHECK(chain->warnings.empty());
  CHECK(std::filesystem::path(chain->inputImage).lexically_normal() ==
        std::filesystem::path(fx::test::repoPath("assets/images/input.hdr")).lexically_normal());
  for (const char* pass :
       {"bloom/extract", "color_grade/grade", "tint_gradient/tint", "tonemap/tonemap"})
    CHECK_MESSAGE(fx::test::findProgram(chain.value(), pass) != nullptr, pass);
  auto image = fx::loadImage(chain->inputImage, fx::ColorSpace::srgb_to_linear);
  REQUIRE_MESSAGE(image.ok(), fx::errorText(image));
  const fx::test::RenderOptions twoFrames{2};
  fx::test::renderEachMode(
      chain.value(), image.value(), twoFrames, [](PassMode mode, const RenderResult& r) {
        double sum = 0;
        bool inRange = true;
        for (size_t k = 0; k < r.output.rgba.size(); ++k) {
          const float v = r.output.rgba[k];
          inRange &= v >= 0.0f && v <= 1.0f;
          if (k % 4 != 3) sum += v;
        }
        CHECK(inRange);
        const double mean = sum / (double(r.output.rgba.size()) * 0.75);
        MESSAGE("post_default chain " << fx::test::modeName(mode) << ": mean " << mean);
        CHECK((mean > 0.1 && mean < 0.9));  // neither black nor washed out
      });
}
