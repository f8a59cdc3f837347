// lens_stars on the GPU in compute and fragment modes against tests/reference/lens_stars.h, and
// against what a single bright pixel must give: N streaks of equal energy along the N
// directions, carrying `intensity` times the bright pass's energy, and nothing elsewhere; NaN
// and Inf contained as in bloom; 1x1 and odd sizes; identities.
#include "tests/reference/lens_stars.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

#include "tests/effects/effect_harness.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::ref::LensStarsParams;

std::string lensStarsChainJson(const LensStarsParams& p) {
  const char* q = p.taps == 3 ? "low" : p.taps == 5 ? "high" : "medium";
  return fx::test::oneEffectChain(
      "lens_stars", "\"threshold\": " + fx::test::paramText(p.threshold) +
                        ", \"knee\": " + fx::test::paramText(p.knee) +
                        ", \"intensity\": " + fx::test::paramText(p.intensity) + ", \"streaks\": " +
                        std::to_string(p.streaks) + ", \"angle\": " + fx::test::paramText(p.angle) +
                        ", \"streak_length\": " + fx::test::paramText(p.streakLength) +
                        ", \"quality\": \"" + q + "\", \"ghosts\": " + std::to_string(p.ghosts) +
                        ", \"ghost_dispersal\": " + fx::test::paramText(p.ghostDispersal) +
                        ", \"halo\": " + fx::test::paramText(p.halo) +
                        ", \"halo_width\": " + fx::test::paramText(p.haloWidth) +
                        ", \"ghost_intensity\": " + fx::test::paramText(p.ghostIntensity));
}

fx::effect::ExpandedChain expandLensStars(const LensStarsParams& p, bool fp32 = true) {
  auto chain = fx::test::chainFromText(
      lensStarsChainJson(p), fp32 ? fx::test::fp32Options() : fx::effect::ExpandOptions{});
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return chain.value();
}

// A black image with one pixel of value v (image order: (x, y) from the top).
fx::Image onePixel(int w, int h, int x, int y, float v) {
  fx::Image img = fx::test::flatImage(w, h, 0, 0, 0, 1);
  float* p = img.pixel(x, y);
  p[0] = p[1] = p[2] = v;
  return img;
}

}  // namespace

TEST_CASE("lens_stars: the GPU is the reference, with and without ghosts and halo") {
  // Each output is the input plus normalised sums of bilinear taps (weights summing to 1 per
  // pass) of values at most V = the brightest bright-pass value; fp32 rounds each of the
  // 3 passes' b taps, the bilinear weights and the sums by a few ulps (6e-8) of V, so 1e-6 V
  // plus 1e-6 of the pixel's own value covers it (measured: about 3e-8 V).
  fx::Image in = fx::test::noiseImage(96, 64, 7, 0.0f, 1.2f);
  for (auto [x, y, v] : {std::tuple{20, 30, 40.0f}, {70, 12, 8.0f}, {48, 50, 3.0f}}) {
    float* p = in.pixel(x, y);
    p[0] = v, p[1] = 0.5f * v, p[2] = 0.25f * v;
  }
  for (int variant = 0; variant < 4; ++variant) {
    LensStarsParams p;
    if (variant == 1) p.streaks = 6, p.angle = 10.0, p.taps = 3;
    if (variant == 2) p.streaks = 5, p.taps = 5, p.ghosts = 4, p.halo = 1.0;
    if (variant == 3) p.streaks = 1, p.angle = -90.0, p.ghosts = 1;
    CAPTURE(variant);
    fx::test::renderEachMode(
        expandLensStars(p), in, [&](PassMode, const fx::test::RenderResult& r) {
          const ImageD ref = fx::ref::flipY(fx::ref::lensStars(fx::ref::toGlOrder(r.input), p));
          const double v = 40.0 - p.threshold;
          const int bad = fx::test::checkNearBy(
              r.output, ref,
              [&](int, int, int, double want) { return 1e-6 * v + 1e-6 * std::abs(want); },
              "lens_stars", 3);
          CHECK(bad == 0);
        });
  }
}

TEST_CASE("lens_stars: one bright pixel makes N equal streaks carrying intensity x its energy") {
  // A pixel of value V over black: the bright pass keeps V - threshold per channel, a quarter of
  // it in its half-resolution pixel. Each streak's weights sum to 1, the 2x bilinear upsampling
  // keeps 4 times the half-resolution sum, so the added light sums to intensity (V - threshold)
  // exactly (fp32: 1e-4 relative), as long as the streaks stay inside the image (here the reach,
  // 64 half-resolution pixels at medium, ends 1 pixel before the border). Split into arms by
  // direction around the half-resolution pixel's centre (outside 3 pixels of it, the part all
  // arms share), each arm carries the same energy: exactly by mirror symmetry for 4 axis
  // directions (1e-4), and within 3% for 6, whose taps fall between pixels and spread by the
  // bilinear filter differently per direction. And nothing lands farther than 8 pixels from
  // every arm (at most 1e-6 of the pixel, the bilinear taps' sideways reach after 3 passes and
  // the upsampling) or beyond the arms' reach.
  const int w = 256, h = 256, sx = 128, sy = 127;  // image order: GL row 128
  const float v = 101.5f;
  for (int n : {4, 6}) {
    LensStarsParams p;
    p.streaks = n, p.angle = 0.0, p.streakLength = 12.0, p.intensity = 0.5;
    CAPTURE(n);
    const fx::Image in = onePixel(w, h, sx, sy, v);
    fx::test::renderEachMode(
        expandLensStars(p), in, [&](PassMode, const fx::test::RenderResult& r) {
          const ImageD out = fx::ref::toGlOrder(r.output);
          const double cx = 2 * (sx / 2) + 1.0, cy = 2 * ((h - 1 - sy) / 2) + 1.0;
          const double pi = std::acos(-1.0);
          double total = 0.0;
          std::vector<double> arm(size_t(n), 0.0);
          int stray = 0;
          for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
              double add = out.at(x, y, 0) - (x == sx && y == h - 1 - sy ? v : 0.0);
              total += add;
              const double dx = x + 0.5 - cx, dy = y + 0.5 - cy, r2 = std::hypot(dx, dy);
              // Arm k runs along -(cos, sin) of direction k: light runs backwards.
              double nearest = 1e9;
              int k = 0;
              for (int j = 0; j < n; ++j) {
                const double th = 2.0 * pi * j / n + pi;
                const double along = dx * std::cos(th) + dy * std::sin(th);
                const double side = std::abs(-dx * std::sin(th) + dy * std::cos(th));
                const double d = along > 0 ? side : r2;
                if (d < nearest) nearest = d, k = j;
              }
              if (r2 > 3.0) arm[size_t(k)] += add;
              if ((nearest > 8.0 || r2 > 2 * 64 + 4) && std::abs(add) > 1e-6 * v && ++stray <= 3)
                MESSAGE("stray light at " << x << ", " << y << ": " << add);
            }
          CHECK(stray == 0);
          const double want = p.intensity * (v - p.threshold);
          CHECK(std::abs(total - want) <= 1e-4 * want);
          double mean = 0.0;
          for (double a : arm) mean += a / n;
          for (int k = 0; k < n; ++k) {
            CAPTURE(k);
            CHECK(std::abs(arm[size_t(k)] - mean) <= (n == 4 ? 1e-4 : 0.03) * mean);
          }
          if (std::getenv("FX_EFFECT_ERRORS"))
            MESSAGE(n << " streaks: total " << total << " of " << want << ", arm 0 " << arm[0]
                      << " mean " << mean);
        });
  }
}

TEST_CASE("lens_stars: NaN and Inf are contained; nothing bright or intensity 0 is identity") {
  // Non-finite pixels count as 0 in the bright pass (and values clamp to 65504), so nothing
  // non-finite spreads: the output is finite wherever the input is, and a NaN or Inf input
  // pixel passes through as it is. Below threshold - knee nothing passes the bright pass, and
  // intensity 0 adds 0: both give the input bit for bit.
  fx::Image in = fx::test::withHardValues(fx::test::noiseImage(64, 48, 3, -0.5f, 4.0f));
  LensStarsParams p;
  p.ghosts = 3, p.halo = 1.0;
  for (bool fp32 : {true, false}) {
    CAPTURE(fp32);
    fx::test::renderEachMode(
        expandLensStars(p, fp32), in, [&](PassMode, const fx::test::RenderResult& r) {
          for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x)
              for (int c = 0; c < 3; ++c) {
                const float i = r.input.pixel(x, y)[c], o = r.output.pixel(x, y)[c];
                if (std::isfinite(i))
                  CHECK_MESSAGE(std::isfinite(o), x << ", " << y);
                else
                  CHECK((std::isnan(i) == std::isnan(o) && (std::isnan(i) || i == o)));
              }
        });
  }
  const fx::Image dim = fx::test::noiseImage(37, 23, 4, 0.0f, 0.7f);
  LensStarsParams off;
  LensStarsParams zero;
  zero.intensity = 0.0;
  for (const LensStarsParams& q : {off, zero})
    fx::test::renderEachMode(
        expandLensStars(q), q.intensity == 0.0 ? in : dim,
        [&](PassMode, const fx::test::RenderResult& r) {
          CHECK(fx::test::checkNear(r.output, fx::ref::toDouble(r.input), 0.0, 0.0, "id") == 0);
        });
}

TEST_CASE("lens_stars: 1x1 and odd sizes match the reference") {
  // As the reference test; the half- and quarter-resolution images floor at 1 pixel.
  for (const auto& item : {std::pair{1, 1}, {1, 3}, {3, 1}, {2, 2}, {37, 23}, {5, 64}, {129, 7}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    CAPTURE(w);
    CAPTURE(h);
    fx::Image in = fx::test::noiseImage(w, h, 9, 0.0f, 6.0f);
    LensStarsParams p;
    p.ghosts = 2, p.halo = 0.5;
    fx::test::renderEachMode(
        expandLensStars(p), in, [&](PassMode, const fx::test::RenderResult& r) {
          CHECK(fx::test::countNonFinite(r.output) == 0);
          const ImageD ref = fx::ref::flipY(fx::ref::lensStars(fx::ref::toGlOrder(r.input), p));
          CHECK(fx::test::checkNearBy(
                    r.output, ref,
                    [](int, int, int, double want) { return 1e-4 + 1e-6 * std::abs(want); }, "odd",
                    3) == 0);
        });
  }
}
