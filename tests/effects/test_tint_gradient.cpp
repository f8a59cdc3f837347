// tint_gradient against tests/reference/tint.h: colours, angles and hue speeds over several
// frames (fx_time advances), grey colours (HSL saturation 0), 1x1 and odd sizes, in compute and
// fragment modes.
#include "tests/effects/color_test_util.h"
#include "tests/reference/tint.h"

namespace {

using fx::effect::PassMode;
using fx::ref::TintParams;

std::string rgb(const fx::ref::Rgb& c) {
  return "[" + fx::test::jsonNumber(c[0]) + ", " + fx::test::jsonNumber(c[1]) + ", " +
         fx::test::jsonNumber(c[2]) + "]";
}

fx::effect::ExpandedChain tintChain(const TintParams& p) {
  fx::effect::ExpandOptions options;
  options.fp32 = true;
  auto chain = fx::test::chainFromText(
      R"({"effects": [{"effect": "tint_gradient", "params": {"color_a": )" + rgb(p.colorA) +
          ", \"color_b\": " + rgb(p.colorB) + ", \"hue_speed\": " +
          fx::test::jsonNumber(p.hueSpeed) + ", \"angle\": " + fx::test::jsonNumber(p.angle) +
          ", \"amount\": " + fx::test::jsonNumber(p.amount) + R"(}}], "output_format": "rgba32f"})",
      options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

TintParams tintGradientFloatParams(TintParams p) {
  for (double* v : {&p.hueSpeed, &p.angle, &p.amount}) *v = float(*v);
  for (double& v : p.colorA) v = float(v);
  for (double& v : p.colorB) v = float(v);
  return p;
}

// The reference output of frame f for image pixel (x, y): the image's rows are top first, GL's
// bottom first.
double tintRef(const TintParams& p, const fx::Image& in, int x, int y, int c, int frame) {
  const double v = in.pixel(x, y)[c];
  if (c == 3) return v;
  const double time = double(float(frame / 60.0));
  return v * fx::ref::tintAt(p, x, in.height - 1 - y, in.width, in.height, time)[size_t(c)];
}

// Renders `frames` frames over `input` and checks each against the reference; returns the worst
// relative error.
double checkFrames(const TintParams& set, const fx::Image& input, int frames, double tol) {
  const TintParams p = tintGradientFloatParams(set);
  const auto chain = tintChain(p);
  const std::vector<fx::Image> inputs(size_t(frames), input);
  double worst = 0;
  fx::test::sequenceEachMode(chain, inputs, [&](PassMode, const std::vector<fx::Image>& out) {
    for (int f = 0; f < frames; ++f) {
      CAPTURE(f);
      const auto w = fx::test::relativeError(
          out[size_t(f)], [&](int x, int y, int c) { return tintRef(p, input, x, y, c, f); }, 0.1);
      CHECK_MESSAGE(w.err <= tol, w.str());
      CHECK(!w.nonFinite);
      worst = std::max(worst, w.err);
    }
  });
  return worst;
}

}  // namespace

TEST_CASE("tint_gradient: colours, angles and turning hues match the reference in fp32") {
  // fp32 with GLSL cos/sin/floor/mod: relative to max(|ref|, 0.1), 1e-5.
  const fx::Image input = fx::test::noiseImage(96, 64, 31, 0.0f, 2.0f);
  const TintParams sets[] = {
      {{1.0, 0.78, 0.6}, {0.6, 0.78, 1.0}, 45.0, 0.0, 1.0},
      {{0.9, 0.1, 0.3}, {0.2, 0.8, 0.4}, -300.0, 30.0, 0.8},  // negative speed wraps below 0
      {{0.05, 0.5, 0.95}, {1.0, 1.0, 0.0}, 200.0, 90.0, 1.0},
      {{0.3, 0.3, 0.9}, {0.7, 0.2, 0.2}, 10.0, 135.0, 0.5},
      {{0.6, 0.4, 0.2}, {0.2, 0.4, 0.6}, 0.0, -45.0, 1.0},
  };
  double worst = 0;
  for (const TintParams& p : sets) {
    CAPTURE(p.hueSpeed);
    CAPTURE(p.angle);
    worst = std::max(worst, checkFrames(p, input, 6, 1e-5));
  }
  MESSAGE("tint_gradient fp32: worst relative error " << worst);
}

TEST_CASE("tint_gradient: grey colours (HSL saturation 0) give no NaN and match the reference") {
  // RGB -> HSL of a grey would divide by max - min = 0; it must give hue 0, saturation 0 and the
  // grey back at any hue. Black and white are the extremes of lightness as well.
  const fx::Image input = fx::test::noiseImage(64, 40, 32, 0.0f, 1.5f);
  const TintParams sets[] = {
      {{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 90.0, 0.0, 1.0},
      {{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 123.0, 60.0, 1.0},
      {{0.25, 0.25, 0.25}, {0.9, 0.2, 0.1}, -77.0, 200.0, 0.7},
      {{1.0, 1.0, 1.0}, {0.999999, 1.0, 1.0}, 360.0, 10.0, 1.0},  // nearly grey: tiny d
  };
  double worst = 0;
  for (const TintParams& p : sets) {
    CAPTURE(p.colorA[0]);
    CAPTURE(p.colorB[0]);
    worst = std::max(worst, checkFrames(p, input, 4, 1e-5));
  }
  MESSAGE("tint_gradient greys: worst relative error " << worst);
  // A grey tint is that grey on every frame, whatever the hue turn.
  const TintParams grey =
      tintGradientFloatParams({{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 90.0, 0.0, 1.0});
  fx::Image ones = fx::test::blankImage(8, 8);
  for (float& v : ones.rgba) v = 1.0f;
  auto out = fx::test::renderSequence(tintChain(grey), {ones, ones, ones}, PassMode::compute);
  REQUIRE(out.ok());
  for (const fx::Image& img : out.value())
    for (size_t k = 0; k < img.rgba.size(); ++k) CHECK(img.rgba[k] == (k % 4 == 3 ? 1.0f : 0.5f));
}

TEST_CASE("tint_gradient: 1x1 and odd sizes") {
  const TintParams p{{0.9, 0.5, 0.2}, {0.1, 0.6, 0.9}, 33.0, 20.0, 1.0};
  for (const auto& item : {std::pair{1, 1}, std::pair{37, 19}, std::pair{2, 129}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    CAPTURE(w);
    CAPTURE(h);
    checkFrames(p, fx::test::noiseImage(w, h, 33, 0.0f, 1.0f), 3, 1e-5);
  }
}

TEST_CASE("tint_gradient: the HSL reference round-trips and is continuous (CPU only)") {
  // The GPU is compared against this formula, so check the formula itself: RGB -> HSL -> RGB
  // is the identity on [0, 1]^3 (greys included), and known colours land on known hues.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    fx::ref::Rgb c = {u(rng), u(rng), u(rng)};
    if (k % 4 == 0) c[1] = c[2] = c[0];  // greys
    const fx::ref::Rgb back = fx::ref::hslToRgb(fx::ref::rgbToHsl(c));
    for (size_t i = 0; i < 3; ++i) worst = std::max(worst, std::abs(back[i] - c[i]));
  }
  CHECK(worst < 1e-12);
  CHECK(fx::ref::rgbToHsl({1, 0, 0})[0] == 0.0);
  CHECK(fx::ref::rgbToHsl({0, 1, 0})[0] == 120.0);
  CHECK(fx::ref::rgbToHsl({0, 0, 1})[0] == 240.0);
  CHECK(fx::ref::rgbToHsl({1, 0, 1})[0] == 300.0);
  const fx::ref::Rgb grey = fx::ref::rgbToHsl({0.3, 0.3, 0.3});
  CHECK(grey[0] == 0.0);
  CHECK(grey[1] == 0.0);
  CHECK(grey[2] == doctest::Approx(0.3));
  // Advancing red's hue by 120 degrees gives green; by 360 gives red again.
  const fx::ref::Rgb g = fx::ref::advanceHue({1, 0, 0}, 120.0);
  CHECK(g[0] == doctest::Approx(0.0));
  CHECK(g[1] == doctest::Approx(1.0));
  CHECK(fx::ref::advanceHue({1, 0, 0}, 360.0)[0] == doctest::Approx(1.0));
  CHECK(fx::ref::wrapHue(-30.0) == 330.0);
  CHECK(fx::ref::wrapHue(720.0) == 0.0);
}
