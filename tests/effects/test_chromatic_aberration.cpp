// chromatic_aberration against tests/reference/chromatic_aberration.h: sample counts, amounts,
// barrel and pincushion distortion and a moved centre; white stays white; the fringes point the
// documented way; amount 0 is the identity; NaN / Inf / 1e6 / negatives / alpha 0, 1x1 and odd
// sizes, in compute and fragment modes.
#include <limits>

#include "engine/effect/effect_file.h"
#include "tests/effects/color_test_util.h"
#include "tests/reference/chromatic_aberration.h"

namespace {

using fx::effect::PassMode;
using fx::ref::AberrationParams;

fx::effect::ExpandedChain aberrationChain(const AberrationParams& p) {
  auto chain = fx::test::chainFromText(
      R"({"output_format": "rgba32f", "effects": [{"effect": "chromatic_aberration", "params": {"amount": )" +
      fx::test::jsonNumber(p.amount) + ", \"samples\": " + std::to_string(p.samples) +
      ", \"distortion\": " + fx::test::jsonNumber(p.distortion) + ", \"center\": [" +
      fx::test::jsonNumber(p.centerX) + ", " + fx::test::jsonNumber(p.centerY) + "]}}]}");
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

AberrationParams chromaticAberrationFloatParams(AberrationParams p) {
  for (double* v : {&p.amount, &p.distortion, &p.centerX, &p.centerY}) *v = float(*v);
  return p;
}

// fp32 error budget: a tap's position (below 200 pixels here) carries about 4 ulps, 6e-5 px;
// bilinear reads move by at most the largest neighbour difference per pixel of position (the
// sanitised inputs span `range`), and the weights sum to 1, so the sum moves by 6e-5 * range;
// the weights' own rounding (exp, division, N terms) adds N ulps of the largest value. The
// tolerance doubles both.
double tolerance(const AberrationParams& p, double range, double magnitude) {
  return 2.0 * (6e-5 * range + p.samples * 1.2e-7 * magnitude);
}

void checkChromaticAberrationAgainstReference(const AberrationParams& set, const fx::Image& input,
                                              double range, double magnitude) {
  const AberrationParams p = chromaticAberrationFloatParams(set);
  fx::test::renderEachMode(
      aberrationChain(p), input, [&](PassMode, const fx::test::RenderResult& r) {
        const fx::ref::ImageD in = fx::ref::toDouble(r.input);
        const double tol = tolerance(p, range, magnitude);
        const auto w =
            fx::test::worstOf(r.output, 4, [&](int x, int y, int c, double g, double* ref) {
              if (c == 3) {
                *ref = r.input.pixel(x, y)[3];
              } else {
                *ref = fx::ref::chromaticAberration(p, in, x, input.height - 1 - y)[size_t(c)];
              }
              return std::abs(g - *ref) / tol;
            });
        CHECK_MESSAGE(w.err <= 1.0, w.str() << " (tolerance " << tol << ")");
        CHECK(!w.nonFinite);
      });
}

}  // namespace

TEST_CASE("chromatic_aberration: sample counts, amounts and distortion match the reference") {
  const fx::Image input = fx::test::noiseImage(97, 61, 71, -1.0f, 2.0f);
  for (const AberrationParams& p :
       {AberrationParams{}, AberrationParams{0.1, 3, 0.0, 0.5, 0.5},
        AberrationParams{0.08, 32, 0.0, 0.5, 0.5}, AberrationParams{0.05, 8, 0.3, 0.5, 0.5},
        AberrationParams{0.05, 5, -0.4, 0.5, 0.5}, AberrationParams{0.1, 7, 0.1, 0.2, 0.7},
        AberrationParams{0.1, 16, 0.5, 0.5, 0.5}}) {
    CAPTURE(p.amount);
    CAPTURE(p.samples);
    CAPTURE(p.distortion);
    checkChromaticAberrationAgainstReference(p, input, 3.0, 2.0);
  }
}

TEST_CASE(
    "chromatic_aberration: white stays white at every sample count, amount 0 is the identity") {
  // Every channel's weights sum to 1, so a constant image is that constant wherever the taps go
  // (clamp-to-edge included), to the rounding of N weights.
  fx::Image white = fx::test::blankImage(80, 45);
  for (float& v : white.rgba) v = 1.0f;
  for (int n : {3, 4, 8, 17, 32})
    for (double distortion : {0.0, 0.5, -0.5}) {
      CAPTURE(n);
      CAPTURE(distortion);
      fx::test::renderEachMode(aberrationChain({0.1, n, distortion, 0.3, 0.6}), white,
                               [&](PassMode, const fx::test::RenderResult& r) {
                                 for (float v : r.output.rgba)
                                   CHECK(std::abs(v - 1.0f) <= n * 1.2e-7);
                               });
    }
  const fx::Image noise = fx::test::noiseImage(67, 33, 72, -2.0f, 3.0f);
  fx::test::renderEachMode(aberrationChain({0.0, 8, 0.0, 0.37, 0.81}), noise,
                           [&](PassMode, const fx::test::RenderResult& r) {
                             for (size_t k = 0; k < r.output.rgba.size(); ++k)
                               CHECK(std::abs(r.output.rgba[k] - r.input.rgba[k]) <=
                                     8 * 1.2e-7 * std::abs(r.input.rgba[k]));
                           });
}

TEST_CASE("chromatic_aberration: red fringes outward, blue inward, green stays") {
  // A bright vertical line right of the centre: red taps read further out, so the red image is
  // pulled towards the centre (its centroid left of the line), blue's away from it; green's
  // response is symmetric about t = 0, so its centroid stays on the line.
  const int w = 129, h = 65, line = 100;
  fx::Image input = fx::test::blankImage(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) input.pixel(x, y)[3] = 1.0f;
    for (int c = 0; c < 3; ++c) input.pixel(line, y)[c] = 1.0f;
  }
  fx::test::renderEachMode(aberrationChain({0.1, 16, 0.0, 0.5, 0.5}), input,
                           [&](PassMode, const fx::test::RenderResult& r) {
                             const int y = h / 2;
                             double centroid[3] = {0, 0, 0}, mass[3] = {0, 0, 0};
                             for (int x = 0; x < w; ++x)
                               for (int c = 0; c < 3; ++c) {
                                 centroid[c] += x * r.output.pixel(x, y)[c];
                                 mass[c] += r.output.pixel(x, y)[c];
                               }
                             for (int c = 0; c < 3; ++c) centroid[c] /= mass[c];
                             CHECK(centroid[0] < line - 1.0);
                             CHECK(centroid[2] > line + 1.0);
                             CHECK(std::abs(centroid[1] - line) < 0.3);
                             // Energy is kept along the row: each channel's weights sum to 1.
                             for (int c = 0; c < 3; ++c)
                               CHECK(mass[c] == doctest::Approx(1.0).epsilon(0.15));
                           });
}

TEST_CASE("chromatic_aberration: NaN, +-Inf, 1e6, negatives and alpha 0 stay finite") {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  fx::Image input = fx::test::noiseImage(48, 32, 73, 0.0f, 1.0f);
  const float hard[] = {nan, inf, -inf, 1e6f, -1e6f, -0.5f};
  for (int k = 0; k < 48 * 32; k += 7) input.rgba[size_t(4 * k + k % 3)] = hard[k % 6];
  for (int k = 0; k < 48 * 32; k += 5) input.rgba[size_t(4 * k + 3)] = 0.0f;
  const AberrationParams p = chromaticAberrationFloatParams({0.1, 8, 0.2, 0.5, 0.5});
  fx::test::renderEachMode(
      aberrationChain(p), input, [&](PassMode, const fx::test::RenderResult& r) {
        const fx::ref::ImageD in = fx::ref::toDouble(r.input);
        const double tol = tolerance(p, 2.0 * 65504.0, 65504.0);
        for (int y = 0; y < 32; ++y)
          for (int x = 0; x < 48; ++x) {
            CAPTURE(x);
            CAPTURE(y);
            const fx::ref::Rgb want = fx::ref::chromaticAberration(p, in, x, 31 - y);
            for (int c = 0; c < 3; ++c) {
              REQUIRE(std::isfinite(r.output.pixel(x, y)[c]));
              CHECK(std::abs(r.output.pixel(x, y)[c] - want[size_t(c)]) <= tol);
            }
            CHECK(r.output.pixel(x, y)[3] == input.pixel(x, y)[3]);  // alpha: the pixel's own
          }
      });
}

TEST_CASE("chromatic_aberration: 1x1 and odd sizes, footprint unbounded") {
  for (const auto& item : {std::pair{1, 1}, std::pair{37, 19}, std::pair{2, 129}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    CAPTURE(w);
    CAPTURE(h);
    checkChromaticAberrationAgainstReference({0.08, 6, 0.2, 0.5, 0.5},
                                             fx::test::noiseImage(w, h, 74, 0.0f, 1.0f), 1.0, 1.0);
  }
  auto desc =
      fx::effect::loadEffectFile(fx::test::repoPath("effects/chromatic_aberration/effect.json"));
  REQUIRE(desc.ok());
  CHECK(!desc->footprintBounded);  // the distortion's reach grows with the viewport
}
