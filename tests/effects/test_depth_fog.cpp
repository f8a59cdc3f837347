// depth_fog against tests/reference/depth_fog.h, on the GPU in compute and fragment modes, with
// scene.depth and the camera given as imports (tests/effects/camera_test_util.h): a
// fronto-parallel plane in uniform fog keeps exp(-density * distance); height fog matches the
// closed form, which matches a quadrature, and its horizontal-ray limit; the sky either way; no
// NaN at the far plane or from Inf input; zero density is the identity.
#include <cmath>
#include <limits>
#include <string>

#include "tests/effects/camera_test_util.h"
#include "tests/effects/color_test_util.h"
#include "tests/reference/depth_fog.h"

namespace {

using fx::test::kFp32Eps;

using fx::effect::PassMode;
using fx::ref::CameraParams;
using fx::ref::DepthFogParams;

std::string depthFogChainJson(const DepthFogParams& p) {
  auto n = [](double v) { return fx::test::jsonNumber(v); };
  return R"({"output_format": "rgba32f", "effects": [{"effect": "depth_fog", "params": {"mode": ")" +
         std::string(p.height ? "height" : "exponential") + R"(", "color": [)" + n(p.color[0]) +
         ", " + n(p.color[1]) + ", " + n(p.color[2]) + R"(], "density": )" + n(p.density) +
         R"(, "height_falloff": )" + n(p.heightFalloff) + R"(, "base_height": )" + n(p.baseHeight) +
         R"(, "start": )" + n(p.start) + R"(, "sky": ")" + (p.keepSky ? "keep" : "fog") +
         R"("}}]})";
}

fx::effect::ExpandedChain depthFogChain(const DepthFogParams& p) {
  auto c = fx::test::chainFromText(depthFogChainJson(p));
  REQUIRE_MESSAGE(c.ok(), fx::errorText(c));
  return std::move(c.value());
}

CameraParams levelCamera(int w, int h, double eyeHeight) {
  CameraParams c;
  c.yfov = 0.9;
  c.znear = 0.1;
  c.zfar = 200.0;
  return fx::test::cameraLooking(c, {0.5, eyeHeight, 2.0}, {0, 0, -1}, w, h);
}

// A depth image of a fronto-parallel plane `z` in front of camera c (looking along -z).
fx::Image planeDepth(const CameraParams& c, int w, int h, double z) {
  fx::Image img = fx::test::blankImage(w, h);
  const float d = float(fx::ref::windowDepth(c, z));
  for (size_t k = 0; k < img.rgba.size(); k += 4) img.rgba[k] = d;
  return img;
}

fx::Image constantColor(int w, int h, float v) {
  fx::Image img = fx::test::blankImage(w, h);
  for (size_t k = 0; k < img.rgba.size(); ++k) img.rgba[k] = k % 4 == 3 ? 0.5f : v;
  return img;
}

// The relative error bound of fx_view_distance at window depth d (tests/effects/test_camera.cpp
// derives it): the linear depth's first-order fp32 bound, times 4, plus 64 roundings.
double distanceRelTol(const CameraParams& c, double d) {
  const fx::ref::Mat4 p = fx::ref::projectionMatrix(c);
  const double ndc = 2.0 * d - 1.0;
  const double num = ndc * p[15] - p[14], den = ndc * p[11] - p[10];
  const double rel = (2.0 * std::abs(ndc * p[15]) + std::abs(p[14])) / std::abs(num) +
                     (2.0 * std::abs(ndc * p[11]) + std::abs(p[10])) / std::abs(den) + 3.0;
  return 4.0 * kFp32Eps * rel + 64.0 * kFp32Eps;
}

// The bound on T = exp(-tau) at one pixel. tau's relative error: the distance's (relD); the
// density at the lower end, exp(-k y), moves by k dy where the height is off by dy (the
// position's 64 roundings of |p| + |eye|, and the length's relD along the ray); the mean
// attenuation g(x) = (1 - exp(-x)) / x has |d ln g / d ln x| <= min(1, x / 2), so it moves by
// that times x's relative error, which is relD plus the ray's 64 roundings over |ray.y| (their
// product with x / 2 stays finite as ray.y -> 0: 64 roundings times k L / 2); 8 roundings for
// the products, and the series' cut-off (1.4e-8). T is then off by T tau rel(tau) plus exp's own
// (3 + 2 tau) ulps (GLSL 4.50, section 8.1), and a factor 4 covers the final mix and fused
// arithmetic.
double fogTol(const DepthFogParams& p, const CameraParams& c, double u, double v, double d) {
  if (!(d < 1.0)) return 0.0;
  const double relD = distanceRelTol(c, d);
  const double dist = fx::ref::viewDistance(c, u, v, d);
  const double len = std::max(dist - p.start, 0.0);
  const fx::ref::Vec3 pos = fx::ref::worldPosition(c, u, v, d), ray = fx::ref::viewRay(c, u, v);
  const double yLow = std::min(pos[1], pos[1] - ray[1] * len);
  const double tau = fx::ref::opticalDepth(p, len, yLow, ray[1]);
  double rel = relD + 8.0 * kFp32Eps + 1.4e-8;
  if (p.height) {
    const double k = p.heightFalloff;
    const double dy =
        64.0 * kFp32Eps * (fx::ref::length(pos) + fx::ref::length(c.eye)) + len * relD;
    const double x = k * std::abs(ray[1]) * len;
    rel += k * dy + std::min(1.0, x / 2.0) * relD +
           64.0 * kFp32Eps * std::min(1.0 / std::max(std::abs(ray[1]), 1e-300), k * len / 2.0);
  }
  const double t = std::exp(-tau);
  return 4.0 * (t * tau * rel + (3.0 + 2.0 * tau) * kFp32Eps * t) + 4.0 * kFp32Eps;
}

}  // namespace

TEST_CASE("depth_fog: a plane in uniform fog keeps exp(-density * distance)") {
  const int w = 64, h = 36;
  const CameraParams c = levelCamera(w, h, 1.0);
  DepthFogParams p;
  p.height = false;
  p.density = 0.07;
  p.color = {0.0, 0.0, 0.0};
  const double z = 12.0;
  const fx::Image depth = planeDepth(c, w, h, z);
  const double d = depth.pixel(0, 0)[0];
  // The float depth of the plane still means 12 m to 1e-4: what the GPU reads.
  CHECK(fx::ref::linearDepth(c, d) == doctest::Approx(z).epsilon(1e-4));
  fx::test::forEachMode([&](PassMode mode) {
    const fx::Image out = fx::test::renderWithDepth(depthFogChain(p), constantColor(w, h, 1.0f),
                                                    depth, fx::test::cameraInputs(c, c), mode);
    int wrong = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double u = (x + 0.5) / w, v = (h - 1 - y + 0.5) / h;
        // The distance along the ray to a plane z ahead is z / cos(angle to the axis).
        const fx::ref::Vec3 ray = fx::ref::viewRay(c, u, v);
        const double cosAngle = -fx::ref::dot(ray, c.back);
        const double dist = fx::ref::linearDepth(c, d) / cosAngle;
        CHECK(dist == doctest::Approx(fx::ref::viewDistance(c, u, v, d)).epsilon(1e-12));
        const double want = std::exp(-p.density * dist);
        const double tol = fogTol(p, c, u, v, d);
        for (int k = 0; k < 3; ++k) wrong += std::abs(out.pixel(x, y)[k] - want) <= tol ? 0 : 1;
        wrong += out.pixel(x, y)[3] == 0.5f ? 0 : 1;
      }
    CHECK(wrong == 0);
  });
}

TEST_CASE("depth_fog: the height fog's closed form matches a quadrature, even for level rays") {
  DepthFogParams p;
  p.density = 0.1;
  p.heightFalloff = 0.6;
  p.baseHeight = 0.5;
  for (double rayY : {0.0, 1e-9, 1e-4, 0.05, 0.3, -0.3, -0.9})
    for (double len : {0.5, 10.0, 80.0}) {
      CAPTURE(rayY);
      CAPTURE(len);
      const double yNear = 1.7, yFar = yNear + rayY * len;
      // Beyond the density's cap (e^60 at the lower end) the closed form is capped on purpose.
      if (-p.heightFalloff * (std::min(yNear, yFar) - p.baseHeight) > 60.0) continue;
      const double closed = fx::ref::opticalDepth(p, len, std::min(yNear, yFar), rayY);
      const double quad = fx::ref::opticalDepthQuadrature(p, len, yNear, rayY);
      CHECK(closed == doctest::Approx(quad).epsilon(1e-9));
    }
  // A level ray: uniform fog at the camera's height.
  const double level = fx::ref::opticalDepth(p, 10.0, 1.7, 0.0);
  CHECK(level == doctest::Approx(0.1 * std::exp(-0.6 * (1.7 - 0.5)) * 10.0).epsilon(1e-15));
}

TEST_CASE("depth_fog: height fog on a wall matches the reference, the level row its limit") {
  const int w = 48, h = 37;  // odd: the middle row looks exactly level
  const double eyeHeight = 1.7;
  const CameraParams c = levelCamera(w, h, eyeHeight);
  DepthFogParams p;
  p.density = 0.15;
  p.heightFalloff = 0.5;
  p.baseHeight = 0.25;
  p.start = 1.5;
  p.color = {0.2, 0.4, 0.8};
  const fx::Image depth = planeDepth(c, w, h, 30.0);
  const fx::Image color = fx::test::noiseImage(w, h, 11, 0.0f, 2.0f);
  fx::test::forEachMode([&](PassMode mode) {
    const fx::Image out = fx::test::renderWithDepth(depthFogChain(p), color, depth,
                                                    fx::test::cameraInputs(c, c), mode);
    int wrong = 0;
    double worst = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double u = (x + 0.5) / w, v = (h - 1 - y + 0.5) / h;
        const double d = depth.pixel(x, y)[0];
        const double t = fx::ref::fogTransmittance(p, c, u, v, d).transmittance;
        // The colour mix scales T's error by |in - colour| <= 2.
        const double tol = 2.0 * fogTol(p, c, u, v, d) + 8.0 * kFp32Eps;
        for (int k = 0; k < 3; ++k) {
          const double want = fx::ref::fogChannel(p, color.pixel(x, y)[k], k, t);
          const double e = std::abs(out.pixel(x, y)[k] - want);
          worst = std::max(worst, e / tol);
          wrong += e <= tol ? 0 : 1;
        }
      }
    CAPTURE(worst);
    CHECK(wrong == 0);
    // The middle row's rays are level: tau = density exp(-k (eye - base)) (D - start).
    const int mid = (h - 1) / 2;
    for (int x = 0; x < w; x += 7) {
      const double u = (x + 0.5) / w, d = depth.pixel(x, mid)[0];
      const double len = fx::ref::viewDistance(c, u, 0.5, d) - p.start;
      const double t = std::exp(-p.density * std::exp(-0.5 * (eyeHeight - 0.25)) * len);
      const double want = fx::ref::fogChannel(p, color.pixel(x, mid)[0], 0, t);
      CHECK(std::abs(out.pixel(x, mid)[0] - want) <=
            2.0 * fogTol(p, c, u, 0.5, d) + 8.0 * kFp32Eps);
    }
  });
}

TEST_CASE("depth_fog: the sky is fog colour or kept; no NaN from the far plane or Inf input") {
  const int w = 37, h = 19;
  const CameraParams c = levelCamera(w, h, 1.0);
  fx::Image depth = planeDepth(c, w, h, 5.0);
  for (int x = 0; x < w; ++x) depth.pixel(x, 0)[0] = 1.0f;  // the top row: sky
  depth.pixel(3, 2)[0] = std::numeric_limits<float>::quiet_NaN();
  depth.pixel(4, 2)[0] = 0.0f;
  fx::Image color = fx::test::noiseImage(w, h, 3, -1.0f, 4.0f);
  const float inf = std::numeric_limits<float>::infinity();
  const float hard[] = {inf, -inf, 1e6f, -1e6f, 65504.0f};
  for (int k = 0; k < 5; ++k) {
    color.pixel(k, 0)[0] = hard[k];
    color.pixel(k, 5)[1] = hard[k];
  }
  for (bool keep : {false, true})
    for (bool height : {false, true}) {
      DepthFogParams p;
      p.keepSky = keep;
      p.height = height;
      CAPTURE(keep);
      CAPTURE(height);
      fx::test::forEachMode([&](PassMode mode) {
        const fx::Image out = fx::test::renderWithDepth(depthFogChain(p), color, depth,
                                                        fx::test::cameraInputs(c, c), mode);
        int nan = 0, skyWrong = 0;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k) {
              const float g = out.pixel(x, y)[k], in = color.pixel(x, y)[k];
              nan += std::isnan(g) ? 1 : 0;
              const bool sky = y == 0 || (x == 3 && y == 2);
              if (sky && k < 3) skyWrong += g == (keep ? in : float(p.color[size_t(k)])) ? 0 : 1;
            }
        CHECK(nan == 0);
        CHECK(skyWrong == 0);
        // Inf in the fogged image stays Inf (T > 0 at 5 m) with its sign.
        CHECK(out.pixel(0, 5)[1] == inf);
        CHECK(out.pixel(1, 5)[1] == -inf);
      });
    }
}

TEST_CASE("depth_fog: zero density and a start beyond the surface are the identity") {
  for (auto [w, h] : {std::pair{1, 1}, std::pair{37, 19}, std::pair{2, 129}}) {
    const CameraParams c = levelCamera(w, h, 1.0);
    const fx::Image depth = planeDepth(c, w, h, 8.0);
    const fx::Image color = fx::test::noiseImage(w, h, 5, -2.0f, 3.0f);
    DepthFogParams none;
    none.density = 0.0;
    DepthFogParams late;
    late.start = 50.0;
    late.height = false;
    for (const DepthFogParams& p : {none, late})
      fx::test::forEachMode([&](PassMode mode) {
        const fx::Image out = fx::test::renderWithDepth(depthFogChain(p), color, depth,
                                                        fx::test::cameraInputs(c, c), mode);
        CHECK(out.rgba == color.rgba);
      });
  }
}
