// film_grain: the pixels against tests/reference/film_grain.h (the GPU hashes the same bits),
// and the statistics that define grain: the mean is kept, the variance follows the luminance
// response in linear and display space, frames differ, a frame repeats, the grain's size sets
// its correlation length; NaN / Inf / 1e6 / negatives / alpha 0, 1x1 and odd sizes, in compute
// and fragment modes.
#include <cstring>
#include <limits>

#include "engine/effect/effect_file.h"
#include "tests/effects/color_test_util.h"
#include "tests/reference/film_grain.h"

namespace {

using fx::effect::PassMode;
using fx::ref::GrainParams;

fx::effect::ExpandedChain grainChain(const GrainParams& p) {
  auto chain = fx::test::chainFromText(
      R"({"output_format": "rgba32f", "effects": [{"effect": "film_grain", "params": {"amount": )" +
      fx::test::jsonNumber(p.amount) + ", \"size\": " + fx::test::jsonNumber(p.size) +
      ", \"space\": \"" + (p.display ? "display" : "linear") +
      "\", \"seed\": " + std::to_string(p.seed) + "}}]}");
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

GrainParams filmGrainFloatParams(GrainParams p) {
  p.amount = float(p.amount);
  p.size = float(p.size);
  return p;
}

// The grain the GPU applied at every pixel of a flat grey image: (out / v - 1) / scale in
// linear space, (out - v) / scale in display space, i.e. g itself.
std::vector<double> grainOf(const GrainParams& p, const fx::Image& out, double v) {
  const double s = fx::ref::grainScale(p, {v, v, v});
  std::vector<double> g;
  for (int k = 0; k < out.width * out.height; ++k) {
    const double o = out.rgba[size_t(4 * k + 1)];
    g.push_back(p.display ? (o - v) / s : (o / v - 1.0) / s);
  }
  return g;
}

uint32_t bits(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

double variance(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / double(v.size() - 1);
}

// Correlation of g with itself shifted by `lag` pixels along x, over a w-wide image.
double lagCorrelation(const std::vector<double>& g, int w, int lag) {
  std::vector<double> a, b;
  for (size_t k = 0; k < g.size(); ++k)
    if (int(k % size_t(w)) + lag < w) a.push_back(g[k]), b.push_back(g[k + size_t(lag)]);
  const double ma = mean(a), mb = mean(b);
  double s = 0;
  for (size_t k = 0; k < a.size(); ++k) s += (a[k] - ma) * (b[k] - mb);
  return s / double(a.size() - 1) / std::sqrt(variance(a) * variance(b));
}

// Every frame of `frames` against the reference. fp32 error budget: the lattice coordinate q
// (up to 130 here) carries about 2 ulps (3e-5), smoothstep's slope is at most 1.5 and g's
// sensitivity to a weight at most 4 |n| <= 14, so g is within 7e-4; 2e-3 allows twice that plus
// inversesqrt's few ulps. The output then differs by scale * that (times |c| in linear space)
// plus an ulp of the colour.
void checkFilmGrainAgainstReference(const GrainParams& set, const fx::Image& input, int frames) {
  const GrainParams p = filmGrainFloatParams(set);
  const std::vector<fx::Image> inputs(size_t(frames), input);
  fx::test::sequenceEachMode(
      grainChain(p), inputs, [&](PassMode, const std::vector<fx::Image>& out) {
        for (int f = 0; f < frames; ++f) {
          CAPTURE(f);
          const auto w =
              fx::test::worstOf(out[size_t(f)], 4, [&](int x, int y, int c, double g, double* ref) {
                const float* in = input.pixel(x, y);
                const fx::ref::Rgb col = {in[0], in[1], in[2]};
                if (c == 3) return *ref = in[3], std::abs(g - in[3]);
                const double grain = fx::ref::grainAt(p, x, input.height - 1 - y, f);
                *ref = fx::ref::filmGrain(p, col, grain)[size_t(c)];
                const double s = fx::ref::grainScale(p, col);
                const double tol = (p.display ? 1.0 : std::abs(in[c])) * s * 2e-3 +
                                   1e-6 * std::max(1.0, std::abs(*ref));
                return std::abs(g - *ref) / tol;
              });
          CHECK_MESSAGE(w.err <= 1.0, w.str());
          CHECK(!w.nonFinite);
        }
      });
}

}  // namespace

TEST_CASE("film_grain: linear and display grain match the reference on every frame") {
  const fx::Image linear = fx::test::noiseImage(96, 64, 61, 0.0f, 2.0f);
  const fx::Image display = fx::test::noiseImage(96, 64, 62, 0.0f, 1.0f);
  for (const GrainParams& p :
       {GrainParams{}, GrainParams{0.3, 1.0, false, 7}, GrainParams{0.05, 6.0, false, 0},
        GrainParams{0.12, 1.5, true, 0}, GrainParams{0.4, 2.5, true, 99}}) {
    CAPTURE(p.amount);
    CAPTURE(p.size);
    CAPTURE(p.display);
    checkFilmGrainAgainstReference(p, p.display ? display : linear, 3);
  }
}

TEST_CASE("film_grain: the mean is kept and the variance follows the luminance response") {
  // Linear: out / c - 1 = amount sqrt(0.18 / Y) g with E[g] = 0 and Var[g] = 1, so the mean is
  // kept and Var(out / c) = amount^2 0.18 / Y: a grey four times brighter has a quarter of the
  // relative variance (photon-noise-like). Display: Var(out - c) = 4 amount^2 L (1 - L).
  // 256x256 pixels over 2 frames with lattice spacing 2: about 2 * 256^2 / (4 * 2^2) = 8192
  // independent values, so the sample mean of g is within 5 / sqrt(8192) = 0.055 of 0 and its
  // variance within 5 sqrt(2 / 8192) = 0.08 (relative) of 1; the bounds use 0.06 and 0.12.
  const int w = 256, h = 256;
  const std::vector<double> levels[2] = {{0.18, 0.72, 0.05}, {0.25, 0.5, 0.8}};
  for (bool display : {false, true})
    for (double v : levels[display ? 1 : 0]) {
      CAPTURE(display);
      CAPTURE(v);
      const GrainParams p = filmGrainFloatParams({0.1, 2.0, display, 3});
      const std::vector<fx::Image> inputs(2, fx::test::greyImage(w, h, float(v)));
      fx::test::sequenceEachMode(grainChain(p), inputs,
                                 [&](PassMode, const std::vector<fx::Image>& out) {
                                   std::vector<double> g = grainOf(p, out[0], float(v));
                                   const std::vector<double> g1 = grainOf(p, out[1], float(v));
                                   g.insert(g.end(), g1.begin(), g1.end());
                                   CHECK(std::abs(mean(g)) < 0.06);
                                   CHECK(std::abs(variance(g) - 1.0) < 0.12);
                                   // The same in the output's own units: the mean colour and the
                                   // predicted variance.
                                   double m = 0;
                                   for (const fx::Image& img : out)
                                     for (int k = 0; k < w * h; ++k) m += img.rgba[size_t(4 * k)];
                                   m /= 2.0 * w * h;
                                   const double s = fx::ref::grainScale(p, {v, v, v});
                                   CHECK(std::abs(m - v) < 0.06 * s * (display ? 1.0 : v));
                                 });
    }
  // No grain on black and white in display space (L (1 - L) = 0), and none on black in linear.
  for (float v : {0.0f, 1.0f})
    for (bool display : {false, true}) {
      if (!display && v == 1.0f) continue;
      const fx::Image flat = fx::test::greyImage(32, 32, v);
      fx::test::renderEachMode(
          grainChain({0.5, 1.0, display, 0}), flat,
          [&](PassMode, const fx::test::RenderResult& r) { CHECK(r.output.rgba == r.input.rgba); });
    }
}

TEST_CASE("film_grain: frame N differs from N+1, a frame renders the same twice, seeds differ") {
  const int w = 128, h = 128;
  const GrainParams p = filmGrainFloatParams({0.2, 1.5, false, 0});
  GrainParams other = p;
  other.seed = 1;
  const std::vector<fx::Image> inputs(3, fx::test::greyImage(w, h, 0.18f));
  fx::test::forEachMode([&](PassMode mode) {
    auto a = fx::test::renderSequence(grainChain(p), inputs, mode);
    auto b = fx::test::renderSequence(grainChain(p), inputs, mode);
    auto c = fx::test::renderSequence(grainChain(other), inputs, mode);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(c.ok());
    // About 128^2 / 1.5^2 = 7300 independent lattice values per frame: two unrelated grains
    // correlate by less than 5 / sqrt(7300 / 4) = 0.12 (4: each pixel blends four values).
    for (size_t f = 0; f < 3; ++f) {
      CAPTURE(f);
      CHECK(a.value()[f].rgba == b.value()[f].rgba);
      const std::vector<double> g = grainOf(p, a.value()[f], 0.18f);
      const std::vector<double> gs = grainOf(p, c.value()[f], 0.18f);
      double r = 0;
      for (size_t k = 0; k < g.size(); ++k) r += g[k] * gs[k];
      CHECK(std::abs(r / double(g.size())) < 0.12);
      if (f == 0) continue;
      const std::vector<double> before = grainOf(p, a.value()[f - 1], 0.18f);
      double rf = 0;
      for (size_t k = 0; k < g.size(); ++k) rf += g[k] * before[k];
      CHECK(std::abs(rf / double(g.size())) < 0.12);
      CHECK(a.value()[f].rgba != a.value()[f - 1].rgba);
    }
  });
}

TEST_CASE("film_grain: the size sets the correlation length") {
  // Pixels whose lattice cells are two or more apart share no lattice value, so at a lag of
  // 2 size + 1 pixels the grain is uncorrelated; neighbours correlate more for bigger grain.
  const int w = 256, h = 128;
  const std::vector<fx::Image> inputs(1, fx::test::greyImage(w, h, 0.5f));
  double lag1[2] = {0, 0};
  int i = 0;
  for (double size : {1.0, 4.0}) {
    const GrainParams p = filmGrainFloatParams({0.1, size, true, 5});
    auto out = fx::test::renderSequence(grainChain(p), inputs, PassMode::compute);
    REQUIRE(out.ok());
    const std::vector<double> g = grainOf(p, out.value()[0], 0.5);
    lag1[i++] = lagCorrelation(g, w, 1);
    const int far = int(2 * size) + 1;
    // Independent cells: |r| below 5 / sqrt(number of independent lattice rows x columns).
    CHECK(std::abs(lagCorrelation(g, w, far)) < 5.0 / std::sqrt(w * h / (size * size) / 4.0));
  }
  CHECK(lag1[1] > lag1[0] + 0.3);
  CHECK(lag1[1] > 0.8);  // 4-pixel grain: neighbours nearly equal
}

TEST_CASE("film_grain: NaN, +-Inf, 1e6, negatives and alpha 0, and amount 0 is the identity") {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  fx::Image input = fx::test::blankImage(16, 8);
  const float rows[8][3] = {{nan, 0.5f, 0.5f},  {inf, 0.5f, 0.5f},   {-inf, 0.5f, 0.5f},
                            {1e6f, 1e6f, 1e6f}, {-1e6f, 2.0f, 0.0f}, {-0.5f, -0.5f, -0.5f},
                            {0.0f, 0.0f, 0.0f}, {0.3f, 0.2f, 0.1f}};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      float* px = input.pixel(x, y);
      for (int c = 0; c < 3; ++c) px[c] = rows[y][c];
      px[3] = x % 2 == 0 ? 0.0f : 1.0f;
    }
  for (bool display : {false, true}) {
    CAPTURE(display);
    const GrainParams p = filmGrainFloatParams({0.3, 1.0, display, 0});
    fx::test::renderEachMode(grainChain(p), input, [&](PassMode, const fx::test::RenderResult& r) {
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
          CAPTURE(x);
          CAPTURE(y);
          const float* in = input.pixel(x, y);
          const float* out = r.output.pixel(x, y);
          CHECK(out[3] == in[3]);  // alpha kept, 0 included
          const double s = fx::ref::grainScale(p, {in[0], in[1], in[2]});
          if (s == 0.0) {  // left as it is: the bits, NaN included
            for (int c = 0; c < 3; ++c) CHECK(bits(out[c]) == bits(in[c]));
          } else {
            for (int c = 0; c < 3; ++c) CHECK(std::isfinite(out[c]));
          }
        }
      // Which rows are left alone: linear, NaN, +-Inf (non-finite Y) and the non-positive Y of
      // rows 4 to 6; 1e6 gets relative grain of 0.3 sqrt(0.18e-6) = 1.3e-4. Display: NaN and
      // +-Inf; 1e6 (L clamps to 1), negatives and black (L = 0) have no grain.
      if (display)
        CHECK(fx::ref::grainScale(p, {1e6, 1e6, 1e6}) == 0.0);
      else
        CHECK(fx::ref::grainScale(p, {1e6, 1e6, 1e6}) == doctest::Approx(1.27e-4).epsilon(0.01));
      CHECK(fx::ref::grainScale(p, {-1e6, 2, 0}) == 0.0);
    });
  }
  for (bool display : {false, true}) {
    const fx::Image noise = fx::test::noiseImage(37, 19, 63, -1.0f, 3.0f);
    fx::test::renderEachMode(
        grainChain({0.0, 2.0, display, 0}), noise,
        [&](PassMode, const fx::test::RenderResult& r) { CHECK(r.output.rgba == r.input.rgba); });
  }
}

TEST_CASE("film_grain: 1x1 and odd sizes, footprint 0") {
  for (const auto& item : {std::pair{1, 1}, std::pair{37, 19}, std::pair{2, 129}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    CAPTURE(w);
    CAPTURE(h);
    checkFilmGrainAgainstReference({0.2, 1.7, false, 4}, fx::test::noiseImage(w, h, 64, 0.0f, 2.0f),
                                   2);
    checkFilmGrainAgainstReference({0.2, 3.0, true, 4}, fx::test::noiseImage(w, h, 65, 0.0f, 1.0f),
                                   2);
  }
  auto desc = fx::effect::loadEffectFile(fx::test::repoPath("effects/film_grain/effect.json"));
  REQUIRE(desc.ok());
  CHECK(desc->footprintBounded);
  CHECK(desc->footprint == 0);
}
