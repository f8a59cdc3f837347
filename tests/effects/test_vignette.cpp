// vignette against tests/reference/vignette.h: both falloffs, round and elliptical, zero radius
// and hard edges, NaN / Inf / 1e6 / negative inputs, alpha, 1x1 and odd sizes, in compute and
// fragment modes.
#include <limits>

#include "engine/effect/effect_file.h"
#include "tests/effects/color_test_util.h"
#include "tests/reference/vignette.h"

namespace {

using fx::effect::PassMode;
using fx::ref::VignetteParams;

fx::effect::ExpandedChain vignetteChain(const VignetteParams& p) {
  auto chain = fx::test::chainFromText(
      R"({"output_format": "rgba32f", "effects": [{"effect": "vignette", "params": {"falloff": ")" +
      std::string(p.optical ? "optical" : "artistic") + R"(", "radius": )" +
      fx::test::jsonNumber(p.radius) + ", \"softness\": " + fx::test::jsonNumber(p.softness) +
      ", \"strength\": " + fx::test::jsonNumber(p.strength) +
      ", \"aspect_correct\": " + (p.aspectCorrect ? "true" : "false") + "}}]}");
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

VignetteParams vignetteFloatParams(VignetteParams p) {
  for (double* v : {&p.radius, &p.softness, &p.strength}) *v = float(*v);
  return p;
}

// The reference gain at image pixel (x, y) (rows top first, GL's bottom first).
double gainAt(const VignetteParams& p, const fx::Image& img, int x, int y) {
  return fx::ref::vignetteGain(
      p, fx::ref::vignetteDistance(p, x, img.height - 1 - y, img.width, img.height));
}

// Renders `input` and checks it against the reference. fp32 error budget: uv, 2 uv - 1, the
// aspect factor and length() give d within about 4e-7 (d <= 2.1); the gain moves by at most
// slope * that (vignetteSlope), and the product c * gain adds half an ulp. 4e-6 * (1 + slope)
// relative to |c| leaves a factor of ten for GPUs' less exact sqrt and division. Pixels whose
// distance is within 1e-5 of a hard edge (softness 0) may fall either side and are skipped.
void checkVignetteAgainstReference(const VignetteParams& set, const fx::Image& input) {
  const VignetteParams p = vignetteFloatParams(set);
  fx::test::renderEachMode(vignetteChain(p), input, [&](PassMode, const fx::test::RenderResult& r) {
    const double slope = fx::ref::vignetteSlope(p);
    const bool hardEdge = !p.optical && p.softness == 0.0;
    const auto w = fx::test::worstOf(r.output, 4, [&](int x, int y, int c, double g, double* ref) {
      const double v = r.input.pixel(x, y)[c];
      const double d =
          fx::ref::vignetteDistance(p, x, input.height - 1 - y, input.width, input.height);
      if (hardEdge && std::abs(d - p.radius) < 1e-5) return *ref = g, 0.0;
      *ref = c == 3 ? v : fx::ref::vignetteApply(gainAt(p, r.input, x, y), v);
      return std::abs(g - *ref) / (std::max(std::abs(v), 1e-30) * (1.0 + slope));
    });
    CHECK_MESSAGE(w.err <= 4e-6, w.str());
    CHECK(!w.nonFinite);
  });
}

}  // namespace

TEST_CASE("vignette: both falloffs, round and elliptical, match the reference") {
  const fx::Image input = fx::test::noiseImage(97, 61, 41, -2.0f, 3.0f);  // negatives too
  const VignetteParams sets[] = {
      {},                             // the defaults: artistic, round
      {false, 0.3, 0.4, 1.0, false},  // elliptical, full strength
      {false, 1.2, 0.05, 0.8, true},  // narrow falloff (steep slope)
      {true, 1.0, 0.0, 1.0, true},    // optical, 45 degrees at the top edge
      {true, 2.5, 0.0, 0.7, false},   // optical, weak, elliptical
      {true, 0.2, 0.0, 1.0, true},    // optical, strong
  };
  for (const VignetteParams& p : sets) {
    CAPTURE(p.optical);
    CAPTURE(p.radius);
    CAPTURE(p.softness);
    checkVignetteAgainstReference(p, input);
  }
}

TEST_CASE("vignette: zero radius and hard edges give no NaN and the reference values") {
  const fx::Image input = fx::test::noiseImage(64, 48, 42, 0.0f, 2.0f);
  // Artistic radius 0: darkening starts at the centre. Softness 0: a hard edge (GLSL's
  // smoothstep would be undefined with equal edges). Optical radius 0: tan(theta) = d / 0, only
  // the axis itself is lit.
  for (const VignetteParams& p :
       {VignetteParams{false, 0.0, 0.7, 1.0, true}, VignetteParams{false, 0.0, 0.0, 1.0, true},
        VignetteParams{false, 0.8, 0.0, 1.0, true}, VignetteParams{false, 0.8, 0.0, 0.5, false},
        VignetteParams{true, 0.0, 0.0, 1.0, true}}) {
    CAPTURE(p.optical);
    CAPTURE(p.radius);
    CAPTURE(p.softness);
    checkVignetteAgainstReference(p, input);
  }
  // Radius 0 at full strength leaves every pixel off the exact centre black: an even-sized
  // image has no pixel at d = 0, so all of it is 0.
  for (bool optical : {false, true}) {
    fx::test::renderEachMode(vignetteChain({optical, 0.0, 0.0, 1.0, true}), input,
                             [&](PassMode, const fx::test::RenderResult& r) {
                               for (size_t k = 0; k < r.output.rgba.size(); ++k)
                                 if (k % 4 != 3) REQUIRE(r.output.rgba[k] == 0.0f);
                             });
  }
}

TEST_CASE("vignette: NaN, +-Inf, 1e6, negatives and alpha 0") {
  // Columns of hard values, under a hard edge at full strength (gain exactly 1 inside, exactly 0
  // outside) and under a soft vignette whose gain lies in (0, 1].
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  const float values[] = {nan, inf, -inf, 1e6f, -1e6f, -0.5f, 0.0f, 3.0f};
  fx::Image input = fx::test::blankImage(64, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 64; ++x) {
      float* p = input.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = values[(x / 2 + c) % 8];
      p[3] = (x + y) % 3 == 0 ? 0.0f : 0.5f;
    }
  const VignetteParams p = vignetteFloatParams({false, 0.5, 0.0, 1.0, false});
  VignetteParams partial = p;
  partial.radius = 0.0;
  partial.softness = 2.0;
  partial.strength = 0.9;
  for (const VignetteParams& set : {p, partial})
    fx::test::renderEachMode(
        vignetteChain(set), input, [&](PassMode, const fx::test::RenderResult& r) {
          for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 64; ++x) {
              const double gain = gainAt(set, input, x, y);
              const double d = fx::ref::vignetteDistance(set, x, 15 - y, 64, 16);
              if (set.softness == 0.0 && std::abs(d - set.radius) < 1e-5) continue;
              for (int c = 0; c < 4; ++c) {
                CAPTURE(x);
                CAPTURE(y);
                CAPTURE(c);
                const float v = input.pixel(x, y)[c], g = r.output.pixel(x, y)[c];
                if (c == 3) {
                  CHECK(g == v);  // alpha kept, 0 included
                } else if (gain == 0.0) {
                  CHECK(g == 0.0f);  // fully dark: 0 even for NaN and +-Inf
                } else if (std::isnan(v)) {
                  CHECK(std::isnan(g));
                } else if (std::isinf(v)) {
                  CHECK(g == v);
                } else {
                  CHECK(std::abs(g - v * gain) <=
                        4e-6 * (1 + fx::ref::vignetteSlope(set)) * std::abs(v));
                }
              }
            }
        });
}

TEST_CASE("vignette: 1x1 and odd sizes, strength 0 is the identity, footprint 0") {
  for (const auto& item :
       {std::pair{1, 1}, std::pair{37, 19}, std::pair{2, 129}, std::pair{129, 2}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    CAPTURE(w);
    CAPTURE(h);
    const fx::Image input = fx::test::noiseImage(w, h, 43, -1.0f, 4.0f);
    checkVignetteAgainstReference({}, input);
    checkVignetteAgainstReference({true, 0.7, 0.0, 1.0, true}, input);
    VignetteParams off;
    off.strength = 0.0;
    fx::test::renderEachMode(
        vignetteChain(off), input, [&](PassMode, const fx::test::RenderResult& r) {
          CHECK(r.output.rgba == r.input.rgba);  // gain 1 - 0 * (1 - v) = 1 exactly
        });
  }
  // A 1x1 image is its own centre: d = 0, gain 1 for artistic falloff.
  fx::Image one = fx::test::noiseImage(1, 1, 44, 0.5f, 1.0f);
  fx::test::renderEachMode(
      vignetteChain({false, 0.0, 0.5, 1.0, true}), one,
      [&](PassMode, const fx::test::RenderResult& r) { CHECK(r.output.rgba == r.input.rgba); });
  auto desc = fx::effect::loadEffectFile(fx::test::repoPath("effects/vignette/effect.json"));
  REQUIRE(desc.ok());
  CHECK(desc->footprintBounded);
  CHECK(desc->footprint == 0);
  CHECK(desc->footprintParam.empty());
}
