// underwater against tests/reference/underwater.h, on the GPU in compute and fragment modes:
// Beer-Lambert absorption with a constant distance and with distances from scene.depth (a plane
// and the sky), all strengths 0 as the exact identity, the wobble on a linear ramp (where
// bilinear reads are exact), the blur as gaussian_blur's, the caustics against the reference and
// moving in time, and hard inputs and sizes.
#include <cmath>
#include <limits>
#include <string>

#include "tests/effects/camera_test_util.h"
#include "tests/effects/color_test_util.h"
#include "tests/reference/blur_testing.h"
#include "tests/reference/underwater.h"

namespace {

using fx::test::kFp32Eps;

using fx::effect::PassMode;
using fx::ref::UnderwaterParams;

std::string underwaterChainJson(const UnderwaterParams& p) {
  auto n = [](double v) { return fx::test::jsonNumber(v); };
  auto c3 = [&](const std::array<double, 3>& c) {
    return "[" + n(c[0]) + ", " + n(c[1]) + ", " + n(c[2]) + "]";
  };
  return R"({"output_format": "rgba32f", "effects": [{"effect": "underwater", "params": {)" +
         std::string("\"wobble\": ") + n(p.wobble) +
         ", \"wobble_frequency\": " + n(p.wobbleFrequency) +
         ", \"wobble_speed\": " + n(p.wobbleSpeed) + ", \"blur\": " + n(p.blur) +
         ", \"water_color\": " + c3(p.waterColor) + ", \"absorption\": " + c3(p.absorption) +
         ", \"use_depth\": " + (p.useDepth ? "1" : "0") +
         ", \"water_distance\": " + n(p.waterDistance) + ", \"caustics\": " + n(p.caustics) +
         ", \"caustic_scale\": " + n(p.causticScale) + ", \"caustic_speed\": " + n(p.causticSpeed) +
         "}}]}";
}

fx::effect::ExpandedChain underwaterChain(const UnderwaterParams& p) {
  auto c = fx::test::chainFromText(underwaterChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(c.ok(), fx::errorText(c));
  return std::move(c.value());
}

// Only absorption: no wobble, blur or caustics, distance constant.
UnderwaterParams absorptionOnly() {
  UnderwaterParams p;
  p.wobble = 0.0;
  p.blur = 0.0;
  p.caustics = 0.0;
  p.useDepth = false;
  return p;
}

// The bound on one channel of the absorption: T = exp(-a D) is off by exp's (3 + 2 a D) ulps
// (GLSL 4.50, 8.1) plus a D's two roundings times a D, so by (5 + 4 a D) kFp32Eps T; the mix
// lit T + w (1 - T) adds that times |lit - w| and 4 roundings of |lit| + |w|. Factor 4 for
// fused arithmetic. relD adds the distance's own relative error.
double absorptionTol(double a, double d, double lit, double w, double relD = 0.0) {
  const double ad = a * d, t = std::exp(-ad);
  const double dt = (5.0 + 4.0 * ad) * kFp32Eps * t + ad * relD * t;
  return 4.0 * (dt * std::abs(lit - w) + 4.0 * kFp32Eps * (std::abs(lit) + std::abs(w)));
}

}  // namespace

TEST_CASE("underwater: Beer-Lambert absorption per channel over a constant distance") {
  const int w = 37, h = 19;
  UnderwaterParams p = absorptionOnly();
  p.waterDistance = 3.5;
  p.absorption = {0.6, 0.12, 0.05};
  const fx::Image input = fx::test::noiseImage(w, h, 21, 0.0f, 3.0f);
  fx::test::renderEachMode(
      underwaterChain(p), input, [&](PassMode, const fx::test::RenderResult& r) {
        int wrong = 0;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k) {
              const double in = r.input.pixel(x, y)[k];
              const double want = fx::ref::waterChannel(p, k, in, 0.0, p.waterDistance);
              const double tol = absorptionTol(p.absorption[size_t(k)], p.waterDistance, in,
                                               p.waterColor[size_t(k)]);
              wrong += std::abs(r.output.pixel(x, y)[k] - want) <= tol ? 0 : 1;
            }
        CHECK(wrong == 0);
        // Red goes first: the red share falls the most.
        CHECK(fx::ref::waterTransmittance(p, 0, 3.5) < fx::ref::waterTransmittance(p, 2, 3.5));
      });
}

TEST_CASE("underwater: distances from scene.depth: a plane z / cos away, the sky all water") {
  const int w = 48, h = 27;
  fx::ref::CameraParams c;
  c.yfov = 0.9;
  c.znear = 0.1;
  c.zfar = 100.0;
  c = fx::test::cameraLooking(c, {0, 1, 0}, {0, 0, -1}, w, h);
  UnderwaterParams p = absorptionOnly();
  p.useDepth = true;
  fx::Image depth = fx::test::blankImage(w, h);
  const float d = float(fx::ref::windowDepth(c, 6.0));
  for (size_t k = 0; k < depth.rgba.size(); k += 4) depth.rgba[k] = d;
  for (int x = 0; x < w; ++x) depth.pixel(x, 0)[0] = 1.0f;  // the top row: sky
  const fx::Image input = fx::test::noiseImage(w, h, 4, 0.0f, 2.0f);
  fx::test::forEachMode([&](PassMode mode) {
    const fx::Image out = fx::test::renderWithDepth(underwaterChain(p), input, depth,
                                                    fx::test::cameraInputs(c, c), mode);
    int wrong = 0, sky = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < 3; ++k) {
          const double g = out.pixel(x, y)[k];
          const double u = (x + 0.5) / w, v = (h - 1 - y + 0.5) / h;
          // The sky (the top row) is fx_far = 100 m along the view axis, so 100 / cos away.
          const double dist = fx::ref::viewDistance(c, u, v, y == 0 ? 1.0 : d);
          const double want = fx::ref::waterChannel(p, k, input.pixel(x, y)[k], 0.0, dist);
          // The distance's relative error near 6 m with near 0.1: under 1e-5 (test_camera.cpp).
          const double tol = absorptionTol(p.absorption[size_t(k)], dist, input.pixel(x, y)[k],
                                           p.waterColor[size_t(k)], 1e-5);
          (y == 0 ? sky : wrong) += std::abs(g - want) <= tol ? 0 : 1;
        }
    CHECK(wrong == 0);
    CHECK(sky == 0);
  });
  // An infinite far plane (fx_far 1e6): the sky is exactly the water's colour.
  c.zfar = 0.0;
  fx::test::forEachMode([&](PassMode mode) {
    const fx::Image out = fx::test::renderWithDepth(underwaterChain(p), input, depth,
                                                    fx::test::cameraInputs(c, c), mode);
    for (int k = 0; k < 3; ++k) CHECK(out.pixel(5, 0)[k] == float(p.waterColor[size_t(k)]));
  });
}

TEST_CASE("underwater: all strengths 0 is the identity, bit for bit, at any size") {
  UnderwaterParams p = absorptionOnly();
  p.absorption = {0, 0, 0};
  for (auto [w, h] : {std::pair{1, 1}, std::pair{37, 19}, std::pair{2, 129}}) {
    fx::Image input = fx::test::noiseImage(w, h, 9, -4.0f, 4.0f);
    input.rgba[0] = std::numeric_limits<float>::infinity();
    input.rgba[1] = -1e6f;
    fx::test::renderEachMode(
        underwaterChain(p), input,
        [&](PassMode, const fx::test::RenderResult& r) { CHECK(r.output.rgba == r.input.rgba); });
  }
}

TEST_CASE("underwater: the wobble reads a linear ramp at the analytic offset") {
  const int w = 96, h = 64;
  UnderwaterParams p = absorptionOnly();
  p.absorption = {0, 0, 0};
  p.wobble = 0.02;  // 1.28 px
  p.wobbleFrequency = 3.0;
  p.wobbleSpeed = 0.7;
  // r = x + 0.5, g = y + 0.5 (GL row, from the bottom): bilinear reads of it are exact away from
  // the clamped border.
  fx::Image ramp = fx::test::blankImage(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* px = ramp.pixel(x, y);
      px[0] = float(x) + 0.5f;
      px[1] = float(h - 1 - y) + 0.5f;
      px[3] = 1.0f;
    }
  fx::test::RenderOptions o;
  o.frames = 7;  // fx_time = 0.1 in the last frame
  fx::test::renderEachMode(
      underwaterChain(p), ramp, o, [&](PassMode, const fx::test::RenderResult& r) {
        int wrong = 0, moved = 0;
        for (int y = 3; y < h - 3; ++y)
          for (int x = 3; x < w - 3; ++x) {
            const int py = h - 1 - y;
            const auto off = fx::ref::wobbleOffset(p, (x + 0.5) / w, (py + 0.5) / h, w, h, 0.1);
            // sin in fp32 of an argument below 2 pi: a few 1e-7 absolute (llvmpipe and NVIDIA are
            // within 2^-20); times the amplitude 1.28 px, plus the ramp's and bilinear weights'
            // roundings of values <= 100 (8 ulps): 1e-4 px.
            const double tol = 1e-4;
            wrong += std::abs(r.output.pixel(x, y)[0] - (x + 0.5 + off[0])) <= tol ? 0 : 1;
            wrong += std::abs(r.output.pixel(x, y)[1] - (py + 0.5 + off[1])) <= tol ? 0 : 1;
            moved += std::abs(off[0]) > 0.5 ? 1 : 0;
          }
        CHECK(wrong == 0);
        CHECK(moved > 100);  // the test would not notice a wobble that does not move
      });
}

TEST_CASE("underwater: the blur is gaussian_blur's") {
  const int w = 41, h = 23;
  UnderwaterParams p = absorptionOnly();
  p.absorption = {0, 0, 0};
  p.blur = 1.5;
  const fx::Image input = fx::test::noiseImage(w, h, 13, 0.0f, 1.0f);
  fx::test::renderEachMode(
      underwaterChain(p), input, [&](PassMode, const fx::test::RenderResult& r) {
        const fx::ref::ImageD ref = fx::ref::gaussianBlur(fx::ref::toDouble(r.input), p.blur);
        // Two passes of normalised weights over values in [0, 1]: 4 ulps per pass, factor 4.
        const auto d =
            fx::test::compare(r.output, [&](int x, int y, int c) { return ref.at(x, y, c); });
        CHECK(d.maxAbs <= 32.0 * kFp32Eps);
      });
}

TEST_CASE("underwater: caustics match the reference, stay in [1, 1 + caustics] and move") {
  const int w = 64, h = 40;
  UnderwaterParams p = absorptionOnly();
  p.absorption = {0, 0, 0};
  p.caustics = 0.8;
  const fx::Image white = [&] {
    fx::Image img = fx::test::blankImage(w, h);
    for (float& v : img.rgba) v = 1.0f;
    return img;
  }();
  fx::test::RenderOptions early, late;
  early.frames = 1;  // t = 0
  late.frames = 31;  // t = 0.5 s
  fx::test::forEachMode([&](PassMode mode) {
    auto a = fx::test::renderChain(underwaterChain(p), white, mode, early.frames);
    auto b = fx::test::renderChain(underwaterChain(p), white, mode, late.frames);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    int wrong = 0, outside = 0, changed = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double u = (x + 0.5) / w, v = (h - 1 - y + 0.5) / h;
        const double want = 1.0 + p.caustics * fx::ref::causticLight(p, u, v, w, h, 0.0);
        const double g = a->output.pixel(x, y)[0];
        // The noise is within 256 ulps (test_blue_noise.cpp); the 8th power multiplies a
        // relative error by 8 and the ridge (1 - |n|) turns the noise's absolute error into
        // one of at most 256 ulps of 1: 8 * 256 ulps, times the strength, plus fp32's pow
        // (exp2 and log2, 16 ulps).
        const double tol = p.caustics * (8.0 * 256.0 + 16.0) * kFp32Eps + 4.0 * kFp32Eps;
        wrong += std::abs(g - want) <= tol ? 0 : 1;
        outside += g >= 1.0 && g <= 1.0 + p.caustics ? 0 : 1;
        changed += std::abs(g - b->output.pixel(x, y)[0]) > 1e-3 ? 1 : 0;
      }
    CHECK(wrong == 0);
    CHECK(outside == 0);
    CHECK(changed > w * h / 4);
  });
}

TEST_CASE("underwater: the defaults on hard input give no NaN where the input has none") {
  const int w = 33, h = 17;
  UnderwaterParams p;
  p.useDepth = false;
  fx::Image input = fx::test::noiseImage(w, h, 2, -1.0f, 5.0f);
  input.pixel(10, 8)[0] = 1e6f;
  input.pixel(11, 8)[1] = -1e6f;
  input.pixel(12, 8)[2] = 65504.0f;
  fx::test::renderEachMode(underwaterChain(p), input,
                           [&](PassMode, const fx::test::RenderResult& r) {
                             int bad = 0;
                             for (float v : r.output.rgba) bad += std::isfinite(v) ? 0 : 1;
                             CHECK(bad == 0);
                           });
}
