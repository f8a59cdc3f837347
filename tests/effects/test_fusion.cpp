// Fused passes (engine/effect/chain_fuse.h) render what the unfused chain renders: in fp32 to
// within an ulp (the only difference is how the compiler contracts the inlined members), and in
// fp16 closer to the double-precision reference, since the intermediates are no longer rounded
// to half floats. Both execution modes; uniform-only updates reach fused members.
#include <cmath>

#include "engine/effect/program_structure.h"
#include "tests/effects/effect_harness.h"
#include "tests/reference/tint.h"

namespace {

using fx::effect::PassMode;

const fx::ref::TintParams kTint{{1.0, 0.75, 0.5}, {0.5, 0.75, 1.0}, 0.0, 30.0, 0.75};

std::string chainText(const char* format, double amount) {
  return std::string(R"({"output_format": ")") + format + R"(", "effects": [
    {"effect": "negative", "params": {"amount": )" +
         std::to_string(amount) + R"(}},
    {"effect": "tint_gradient", "params": {"color_a": [1.0, 0.75, 0.5],
      "color_b": [0.5, 0.75, 1.0], "hue_speed": 0, "angle": 30, "amount": 0.75}},
    {"effect": "negative", "params": {"amount": 0.3125}},
    {"effect": "color_grade", "params": {"contrast": 1.125, "saturation": 1.25,
      "lut_strength": 0}}]})";
}

fx::effect::ExpandedChain expandFusion(const std::string& text, bool fuse, bool fp32) {
  fx::effect::ExpandOptions options;
  options.fuse = fuse;
  options.fp32 = fp32;
  auto chain = fx::test::chainFromText(text, options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  CHECK(chain->programs.size() == (fuse ? 1u : 4u));
  return std::move(chain).value();
}

fx::Image renderFusion(const fx::effect::ExpandedChain& chain, const fx::Image& input,
                       PassMode mode) {
  auto r = fx::test::renderChain(chain, input, mode);
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  return r->output;
}

// Units in the last place between two floats (0 when equal, also for equal infinities).
double ulps(float a, float b) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return 0;
  const float scale = std::max(std::abs(a), std::abs(b));
  return std::abs(double(a) - double(b)) / double(std::nextafter(scale, INFINITY) - scale);
}

// The chain in double precision at image pixel (x, y), channel c < 3; grade without a LUT is
// contrast around 0.18 and saturation around Rec.709 luminance (tests/reference/color_grade.h
// has the whole grade; these two steps are all this chain asks of it).
double reference(const fx::Image& in, int x, int y, int c) {
  const int glY = in.height - 1 - y;
  const fx::ref::Rgb tint = fx::ref::tintAt(kTint, x, glY, in.width, in.height, 0.0);
  fx::ref::Rgb v;
  for (size_t i = 0; i < 3; ++i) {
    double s = in.pixel(x, y)[i];
    s = s + (1.0 - 2.0 * s) * 0.5;
    s *= tint[i];
    v[i] = s + (1.0 - 2.0 * s) * 0.3125;
    const double m = std::abs(v[i]) / 0.18;
    v[i] = m > 0 ? std::copysign(0.18 * std::pow(m, 1.125), v[i]) : 0.0;
  }
  const double y709 = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
  return y709 + (v[size_t(c)] - y709) * 1.25;
}

}  // namespace

TEST_CASE("fusion: in fp32 the fused chain equals the unfused one to an ulp, both modes") {
  const fx::Image input = fx::test::noiseImage(67, 45, 5, 0.0f, 1.5f);
  const std::string text = chainText("rgba32f", 0.5);
  const auto fused = expandFusion(text, true, true), unfused = expandFusion(text, false, true);
  fx::test::forEachMode([&](PassMode mode) {
    const fx::Image a = renderFusion(fused, input, mode), b = renderFusion(unfused, input, mode);
    double worst = 0;
    for (size_t k = 0; k < a.rgba.size(); ++k) worst = std::max(worst, ulps(a.rgba[k], b.rgba[k]));
    MESSAGE("fp32 fused vs unfused: " << worst << " ulp");
    CHECK(worst <= 1.0);
  });
}

TEST_CASE("fusion: in fp16 the fused chain is closer to the double-precision reference") {
  const fx::Image input = fx::test::noiseImage(67, 45, 6, 0.0f, 1.5f);
  const std::string text = chainText("rgba16f", 0.5);
  const auto fused = expandFusion(text, true, false), unfused = expandFusion(text, false, false);
  fx::test::forEachMode([&](PassMode mode) {
    const fx::Image a = renderFusion(fused, input, mode), b = renderFusion(unfused, input, mode);
    double maxA = 0, maxB = 0, sumA = 0, sumB = 0;
    for (int y = 0; y < input.height; ++y)
      for (int x = 0; x < input.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const double ref = reference(input, x, y, c);
          const double ea = std::abs(a.pixel(x, y)[c] - ref), eb = std::abs(b.pixel(x, y)[c] - ref);
          maxA = std::max(maxA, ea), maxB = std::max(maxB, eb);
          sumA += ea * ea, sumB += eb * eb;
        }
    const double n = 3.0 * input.width * input.height;
    MESSAGE("fp16 error, fused: max " << maxA << " rms " << std::sqrt(sumA / n) << "; unfused: max "
                                      << maxB << " rms " << std::sqrt(sumB / n));
    // Both end in one rgba16f store (2^-11 relative); unfused rounds three more times.
    CHECK(maxA <= 1.5 * std::ldexp(1.0, -11) * 1.5);
    CHECK(std::sqrt(sumA / n) < std::sqrt(sumB / n));
    CHECK(maxA <= maxB);
  });
}

TEST_CASE("fusion: a uniform-only update reaches each member of a fused pass") {
  const fx::Image input = fx::test::noiseImage(33, 17, 7, 0.0f, 1.0f);
  const auto before = expandFusion(chainText("rgba32f", 0.5), true, true);
  const auto after = expandFusion(chainText("rgba32f", 0.125), true, true);
  fx::test::glContext();
  for (PassMode mode : {PassMode::compute, PassMode::fragment}) {
    INFO("mode: " << fx::test::modeName(mode));
    const auto a = fx::effect::withMode(before, mode), b = fx::effect::withMode(after, mode);
    REQUIRE(fx::effect::sameStructure(a, b));
    auto plan = fx::graph::compile(a.graph, {input.width, input.height});
    REQUIRE(plan.ok());
    fx::gl::Executor ex;
    ex.setImportImage(fx::graph::kSceneColor, input, fx::graph::Format::rgba32f);
    REQUIRE(ex.prepare(plan.value(), a).ok());
    ex.runFrame({});
    ex.updateUniforms(b);
    ex.runFrame({});
    auto updated = ex.readImage(fx::graph::kOutput);
    REQUIRE(updated.ok());
    CHECK(updated->rgba == renderFusion(after, input, mode).rgba);
    CHECK(updated->rgba != renderFusion(before, input, mode).rgba);
  }
}
