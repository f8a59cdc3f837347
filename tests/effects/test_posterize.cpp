// posterize against tests/reference/posterize.h: levels 1, 2, 5, 16 and 256, rgb and Oklab
// lightness, no / ordered / noise dithering, the mean a dither keeps, greys, NaN / Inf / 1e6 /
// negatives / alpha 0, 1x1 and odd sizes, in compute and fragment modes.
#include <limits>
#include <set>

#include "engine/effect/effect_file.h"
#include "tests/effects/color_test_util.h"
#include "tests/reference/posterize.h"

namespace {

using fx::effect::PassMode;
using fx::ref::Dither;
using fx::ref::PosterizeParams;

const char* ditherName(Dither d) {
  return d == Dither::none ? "none" : d == Dither::ordered ? "ordered" : "noise";
}

fx::effect::ExpandedChain posterizeChain(const PosterizeParams& p,
                                         const std::string& format = "rgba32f") {
  auto chain = fx::test::chainFromText(
      R"({"output_format": ")" + format +
      R"(", "effects": [{"effect": "posterize", "params": {"levels": )" + std::to_string(p.levels) +
      R"(, "mode": ")" + (p.oklab ? "oklab_lightness" : "rgb") + R"(", "dither": ")" +
      ditherName(p.dither) + "\"}}]}");
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

// Checks every pixel against the reference; returns the fraction skipped. rgb mode: fp32 forms
// v (n - 1) + t with an error of an ulp or two, so values within 1e-5 / (n - 1) of a step of
// floor() may round either way and are skipped; the rest land on the same step, k / (n - 1),
// which one division rounds (1e-6 covers it). Oklab: the fp32 cube roots and sRGB decode put L
// within about 1e-5 (steps closer than 1e-4 are skipped), and converting back (cubes, matrices
// with coefficients up to 4, the sRGB encode's pow) leaves the output within 2e-4 of the
// double-precision value; on [0, 1] that is 0.05 of an 8-bit step.
double checkPosterizeAgainstReference(const PosterizeParams& p, const fx::Image& input) {
  double skippedShare = 0;
  fx::test::renderEachMode(
      posterizeChain(p), input, [&](PassMode, const fx::test::RenderResult& r) {
        const double minMargin = p.oklab ? 1e-4 : 1e-5 / std::max(1, p.levels - 1);
        const double tol = p.oklab ? 2e-4 : 1e-6;
        int skipped = 0;
        double worst = 0;
        for (int y = 0; y < input.height; ++y)
          for (int x = 0; x < input.width; ++x) {
            const float* in = r.input.pixel(x, y);
            const float* g = r.output.pixel(x, y);
            double margin = 1;
            const fx::ref::Rgb want =
                fx::ref::posterize(p, {in[0], in[1], in[2]}, x, input.height - 1 - y, &margin);
            CHECK(g[3] == in[3]);
            if (margin < minMargin) {
              ++skipped;
              continue;
            }
            for (int c = 0; c < 3; ++c) {
              worst = std::max(worst, std::abs(g[c] - want[size_t(c)]));
              if (std::abs(g[c] - want[size_t(c)]) > tol) {
                CAPTURE(x);
                CAPTURE(y);
                CAPTURE(c);
                CHECK(g[c] == doctest::Approx(want[size_t(c)]));
              }
            }
          }
        CHECK(worst <= tol);
        skippedShare = double(skipped) / (input.width * input.height);
      });
  return skippedShare;
}

}  // namespace

TEST_CASE("posterize: rgb and Oklab lightness, every dither, match the reference") {
  const fx::Image input = fx::test::noiseImage(67, 43, 51, -0.2f, 1.2f);  // outside [0, 1] too
  for (bool oklab : {false, true})
    for (Dither d : {Dither::none, Dither::ordered, Dither::noise})
      for (int levels : {2, 5, 16}) {
        CAPTURE(oklab);
        CAPTURE(ditherName(d));
        CAPTURE(levels);
        const double skipped = checkPosterizeAgainstReference({levels, oklab, d}, input);
        CHECK(skipped < 0.01);  // the check compares nearly every pixel
      }
}

TEST_CASE("posterize: levels = 1 is one level and levels = 256 keeps 8-bit values") {
  const fx::Image input = fx::test::noiseImage(40, 30, 52, -0.5f, 1.5f);
  for (Dither d : {Dither::none, Dither::ordered, Dither::noise}) {
    CAPTURE(ditherName(d));
    fx::test::renderEachMode(posterizeChain({1, false, d}), input,
                             [&](PassMode, const fx::test::RenderResult& r) {
                               for (size_t k = 0; k < r.output.rgba.size(); ++k)
                                 CHECK(r.output.rgba[k] == (k % 4 == 3 ? r.input.rgba[k] : 0.5f));
                             });
    checkPosterizeAgainstReference({1, true, d}, input);  // Oklab: L = 0.5, hue and chroma kept
  }
  // Every 8-bit value k / 255 through 256 levels without dithering: the same value, exactly in
  // an rgba8 output and to the division's rounding in rgba32f.
  fx::Image ramp = fx::test::blankImage(256, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 256; ++x)
      for (int c = 0; c < 4; ++c) ramp.pixel(x, y)[c] = float((x + 85 * c * y) % 256) / 255.0f;
  fx::test::renderEachMode(posterizeChain({256, false, Dither::none}, "rgba8"), ramp,
                           [&](PassMode, const fx::test::RenderResult& r) {
                             int wrong = 0;
                             for (size_t k = 0; k < r.output.rgba.size(); ++k)
                               wrong += std::lround(r.output.rgba[k] * 255.0f) !=
                                        std::lround(r.input.rgba[k] * 255.0f);
                             CHECK(wrong == 0);
                           });
  fx::test::renderEachMode(posterizeChain({256, false, Dither::none}), ramp,
                           [&](PassMode, const fx::test::RenderResult& r) {
                             for (size_t k = 0; k < r.output.rgba.size(); ++k)
                               CHECK(std::abs(r.output.rgba[k] - r.input.rgba[k]) <= 1e-7);
                           });
}

TEST_CASE("posterize: dithering keeps a flat region's mean, greys stay grey") {
  // Ordered: the 64 thresholds (k + 0.5) / 64 of every 8x8 tile turn v into floor and floor + 1
  // in the right proportion to 1/64, so each tile's mean is v within 0.5 / 64 of a step.
  // Noise: each pixel is one of two neighbouring levels, Bernoulli with p = frac(v (n - 1)), so
  // the mean over 64x64 pixels lies within 5 sqrt(p (1 - p) / 4096) steps of v.
  const int levels = 4;
  const double step = 1.0 / (levels - 1);
  for (float v : {0.1f, 0.37f, 0.5f, 0.81f}) {
    CAPTURE(v);
    const fx::Image flat = fx::test::greyImage(64, 64, v);
    fx::test::renderEachMode(posterizeChain({levels, false, Dither::ordered}), flat,
                             [&](PassMode, const fx::test::RenderResult& r) {
                               for (int ty = 0; ty < 8; ++ty)
                                 for (int tx = 0; tx < 8; ++tx) {
                                   double sum = 0;
                                   for (int y = 0; y < 8; ++y)
                                     for (int x = 0; x < 8; ++x)
                                       sum += r.output.pixel(8 * tx + x, 8 * ty + y)[0];
                                   CHECK(std::abs(sum / 64.0 - v) <= 0.5 / 64.0 * step + 1e-6);
                                 }
                             });
    fx::test::renderEachMode(
        posterizeChain({levels, false, Dither::noise}), flat,
        [&](PassMode, const fx::test::RenderResult& r) {
          double sum = 0;
          for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) sum += r.output.pixel(x, y)[1];
          const double f = v * (levels - 1) - std::floor(v * (levels - 1));
          CHECK(std::abs(sum / 4096.0 - v) <= 5.0 * std::sqrt(f * (1 - f) / 4096.0) * step + 1e-6);
        });
  }
  // Greys: one threshold for all three channels keeps r = g = b; in Oklab a grey has a = b = 0,
  // so it comes back grey to the fp32 matrices' rounding.
  fx::Image greys = fx::test::noiseImage(48, 32, 53, 0.0f, 1.0f);
  for (int k = 0; k < 48 * 32; ++k)
    greys.rgba[size_t(4 * k + 1)] = greys.rgba[size_t(4 * k + 2)] = greys.rgba[size_t(4 * k)];
  for (bool oklab : {false, true})
    for (Dither d : {Dither::none, Dither::ordered, Dither::noise})
      fx::test::renderEachMode(posterizeChain({6, oklab, d}), greys,
                               [&](PassMode, const fx::test::RenderResult& r) {
                                 for (int k = 0; k < 48 * 32; ++k) {
                                   const float* g = &r.output.rgba[size_t(4 * k)];
                                   CHECK(std::abs(g[0] - g[1]) <= (oklab ? 1e-4 : 0.0));
                                   CHECK(std::abs(g[0] - g[2]) <= (oklab ? 1e-4 : 0.0));
                                 }
                               });
}

TEST_CASE("posterize: NaN, +-Inf, 1e6, negatives and alpha 0") {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  const float values[] = {nan, inf, -inf, 1e6f, -1e6f, -0.5f, 0.0f, 1.0f};
  const float expected[] = {0, 1, 0, 1, 0, 0, 0, 1};  // for levels >= 2, rgb mode
  fx::Image input = fx::test::blankImage(32, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 32; ++x) {
      float* p = input.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = values[(x + c) % 8];
      p[3] = x % 2 == 0 ? 0.0f : 0.25f;
    }
  for (Dither d : {Dither::none, Dither::ordered, Dither::noise})
    for (int levels : {2, 7, 256}) {
      CAPTURE(ditherName(d));
      CAPTURE(levels);
      fx::test::renderEachMode(
          posterizeChain({levels, false, d}), input,
          [&](PassMode, const fx::test::RenderResult& r) {
            for (int y = 0; y < 8; ++y)
              for (int x = 0; x < 32; ++x)
                for (int c = 0; c < 4; ++c)
                  CHECK(r.output.pixel(x, y)[c] ==
                        (c == 3 ? input.pixel(x, y)[3] : expected[(x + c) % 8]));
          });
      checkPosterizeAgainstReference({levels, true, d},
                                     input);  // Oklab: finite, the reference's values
    }
}

TEST_CASE("posterize: 1x1 and odd sizes, the Bayer matrix and Oklab (CPU), footprint 0") {
  for (const auto& item : {std::pair{1, 1}, std::pair{37, 19}, std::pair{3, 101}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    CAPTURE(w);
    CAPTURE(h);
    const fx::Image input = fx::test::noiseImage(w, h, 54, 0.0f, 1.0f);
    checkPosterizeAgainstReference({3, false, Dither::ordered}, input);
    checkPosterizeAgainstReference({8, true, Dither::noise}, input);
  }
  // The closed form is the recursive Bayer matrix: a permutation of 0..63 whose top-left 2x2 is
  // [0 2; 3 1] times 16, and every 2x2 block holds one value from each quarter of the range.
  std::set<int> seen;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) seen.insert(fx::ref::bayer8(x, y));
  CHECK(seen.size() == 64);
  CHECK(*seen.rbegin() == 63);
  CHECK(fx::ref::bayer8(0, 0) == 0);
  CHECK(fx::ref::bayer8(1, 0) == 32);
  CHECK(fx::ref::bayer8(0, 1) == 48);
  CHECK(fx::ref::bayer8(1, 1) == 16);
  for (int by = 0; by < 8; by += 2)
    for (int bx = 0; bx < 8; bx += 2) {
      std::set<int> quarters;
      for (int k = 0; k < 4; ++k) quarters.insert(fx::ref::bayer8(bx + k % 2, by + k / 2) / 16);
      CHECK(quarters.size() == 4);
    }
  // Oklab: white is L = 1, a = b = 0; the two directions are inverses.
  const fx::ref::Rgb white = fx::ref::linearToOklab({1, 1, 1});
  CHECK(white[0] == doctest::Approx(1.0).epsilon(1e-6));
  CHECK(std::abs(white[1]) < 1e-6);
  CHECK(std::abs(white[2]) < 1e-6);
  const fx::ref::Rgb back = fx::ref::oklabToLinear(fx::ref::linearToOklab({0.2, 0.5, 0.9}));
  CHECK(back[0] == doctest::Approx(0.2).epsilon(1e-6));
  CHECK(back[2] == doctest::Approx(0.9).epsilon(1e-6));
  auto desc = fx::effect::loadEffectFile(fx::test::repoPath("effects/posterize/effect.json"));
  REQUIRE(desc.ok());
  CHECK(desc->footprintBounded);
  CHECK(desc->footprint == 0);
}
