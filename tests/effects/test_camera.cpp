// effects/common/camera.glsl through tests/effects/camera_probe against tests/reference/camera.h:
// linear depth, view distance, view and world positions, the view ray, the eye and last frame's
// uv, for a perspective, an infinite perspective and an orthographic camera, from a scene.depth
// given as an import, in compute and fragment modes. The far plane and depths that are not in
// [0, 1) give finite values.
#include <cmath>
#include <limits>
#include <string>

#include "tests/effects/camera_test_util.h"
#include "tests/effects/color_test_util.h"
#include "tests/reference/camera.h"

namespace {

using fx::test::kFp32Eps;

using fx::effect::PassMode;
using fx::ref::CameraParams;
using fx::ref::Vec3;

constexpr int kProbeW = 61, kProbeH = 37;

// A camera at `eye` looking along `forward`, level with the world's +y, for the probe's size.
CameraParams cameraLooking(const CameraParams& c, const Vec3& eye, const Vec3& forward) {
  return fx::test::cameraLooking(c, eye, forward, kProbeW, kProbeH);
}

CameraParams lookingCamera() {
  CameraParams c;
  c.yfov = 0.8;
  c.znear = 0.1;
  c.zfar = 100.0;
  return cameraLooking(c, {1, 2, 3}, {0.3, -0.4, -1});
}

CameraParams infinitePerspective() {
  CameraParams c;
  c.yfov = 1.1;
  c.znear = 0.05;
  c.zfar = 0.0;
  return cameraLooking(c, {-4, 1, 0.5}, {1, 0.1, 0.2});
}

CameraParams orthographic() {
  CameraParams c;
  c.perspective = false;
  c.ymag = 3.0;
  c.znear = 0.5;
  c.zfar = 50.0;
  return cameraLooking(c, {2, 5, -1}, {-0.2, -1, 0.3});
}

// The previous frame's camera: the same one moved a little.
CameraParams moved(CameraParams c) {
  c.eye = fx::ref::add(c.eye, {0.3, -0.2, 0.5});
  return c;
}

// Depths covering the view range log-uniformly (so both ends are dense), with the top row at the
// far plane (d = 1) and a few pixels holding what a depth buffer never does: 0, above 1, NaN.
fx::Image depthImage(const CameraParams& c) {
  fx::Image img = fx::test::blankImage(kProbeW, kProbeH);
  const double lo = c.znear * 1.001, hi = (c.zfar > 0 ? c.zfar : 1.0e4) * 0.999;
  for (int y = 0; y < kProbeH; ++y)
    for (int x = 0; x < kProbeW; ++x) {
      const double t = double(y * kProbeW + x) / (kProbeW * kProbeH - 1);
      const double z = lo * std::pow(hi / lo, t);
      img.pixel(x, y)[0] = y == 0 ? 1.0f : float(fx::ref::windowDepth(c, z));
    }
  img.pixel(1, 1)[0] = 0.0f;
  img.pixel(2, 1)[0] = 1.5f;
  img.pixel(3, 1)[0] = std::numeric_limits<float>::quiet_NaN();
  img.pixel(4, 1)[0] = std::numeric_limits<float>::infinity();
  return img;
}

fx::effect::ExpandedChain cameraProbe(const std::string& what) {
  return fx::test::probeChain("camera_probe", R"({"what": ")" + what + "\"}");
}

fx::Image renderCamera(const std::string& what, const CameraParams& c, PassMode mode) {
  return fx::test::renderWithDepth(cameraProbe(what), fx::test::blankImage(kProbeW, kProbeH),
                                   depthImage(c), fx::test::cameraInputs(c, moved(c)), mode);
}

// The first-order fp32 error bound of fx_linear_depth at window depth d: z = num / den with
// num = ndc P33 - P32 and den = ndc P23 - P22. Each rounded input and operation contributes
// kFp32Eps relative to the magnitudes it combines, so num is off by kFp32Eps (2 |ndc P33| + |P32| +
// |num|), den likewise, and the quotient adds one more kFp32Eps; the relative bound is the sum over
// |num| and |den|. That is what the cancellation near the far plane amplifies (den -> 0 for a
// perspective camera). A factor 4 covers GLSL's division (2.5 ulps) and fused arithmetic.
double linearDepthTol(const CameraParams& c, double d) {
  if (!(d < 1.0)) return 0.0;  // fx_far exactly
  const fx::ref::Mat4 p = fx::ref::projectionMatrix(c);
  const double ndc = 2.0 * d - 1.0;
  const double num = ndc * p[15] - p[14], den = ndc * p[11] - p[10];
  const double rel = (2.0 * std::abs(ndc * p[15]) + std::abs(p[14])) / std::abs(num) +
                     (2.0 * std::abs(ndc * p[11]) + std::abs(p[10])) / std::abs(den) + 3.0;
  return 4.0 * kFp32Eps * rel * fx::ref::linearDepth(c, d);
}

// Positions scale with the depth along their ray, so the depth's relative error carries over to
// them; the ray's two unprojected points and the line through them add a few roundings of the
// magnitudes involved (the point, the near-plane point, and for world space the eye), 64 kFp32Eps
// of their sum covering the 4x4 products and the division by w.
double positionTol(const CameraParams& c, double u, double v, double d, bool world) {
  const double z = fx::ref::linearDepth(c, d);
  const double p = fx::ref::length(fx::ref::viewPosition(c, u, v, d));
  const double nearPoint = fx::ref::length(fx::ref::viewPosition(c, u, v, 0.0));
  const double eye = world ? fx::ref::length(c.eye) : 0.0;
  return linearDepthTol(c, d) / z * p + 64.0 * kFp32Eps * (p + nearPoint + eye);
}

struct Check {
  int checked = 0, wrong = 0, nonFinite = 0;
  double worst = 0;  // error over tolerance
  double worstGpu = 0, worstWant = 0;
};

void expectNear(Check& k, double gpu, double want, double tol) {
  ++k.checked;
  if (!std::isfinite(gpu)) {
    ++k.nonFinite;
    return;
  }
  const double e = std::abs(gpu - want);
  if (e / std::max(tol, 1e-300) > k.worst) {
    k.worst = e / std::max(tol, 1e-300);
    k.worstGpu = gpu;
    k.worstWant = want;
  }
  if (e > tol) ++k.wrong;
}

void report(const Check& k) {
  CAPTURE(k.worst);
  CAPTURE(k.worstGpu);
  CAPTURE(k.worstWant);
  CHECK(k.checked > 0);
  CHECK(k.nonFinite == 0);
  CHECK(k.wrong == 0);
}

// Every pixel of every probe output against the reference, for one camera.
void checkCamera(const CameraParams& c) {
  const fx::Image depth = depthImage(c);
  fx::test::forEachMode([&](PassMode mode) {
    for (const std::string what : {"depth", "view", "world", "ray", "eye", "prev_uv"}) {
      CAPTURE(what);
      const fx::Image out = renderCamera(what, c, mode);
      Check k;
      for (int y = 0; y < kProbeH; ++y)
        for (int x = 0; x < kProbeW; ++x) {
          const double u = (x + 0.5) / kProbeW, v = (kProbeH - 1 - y + 0.5) / kProbeH;
          const double d = depth.pixel(x, y)[0];
          const float* g = out.pixel(x, y);
          const std::string w = what;
          if (w == "depth") {
            const double z = fx::ref::linearDepth(c, d);
            expectNear(k, g[0], z, linearDepthTol(c, d));
            const double dist = fx::ref::viewDistance(c, u, v, d);
            expectNear(k, g[1], dist, linearDepthTol(c, d) / z * dist + 64.0 * kFp32Eps * dist);
            expectNear(k, g[2], std::isnan(d) || d >= 1.0 ? 1.0 : 0.0, 0.0);
          } else if (w == "view" || w == "world") {
            const Vec3 p = w == "view" ? fx::ref::viewPosition(c, u, v, d)
                                       : fx::ref::worldPosition(c, u, v, d);
            const double tol = positionTol(c, u, v, d, w == "world");
            for (int i = 0; i < 3; ++i) expectNear(k, g[i], p[size_t(i)], tol);
          } else if (w == "ray") {
            // A unit vector from differences of unprojected points: 64 kFp32Eps as above.
            const Vec3 r = fx::ref::viewRay(c, u, v);
            for (int i = 0; i < 3; ++i) expectNear(k, g[i], r[size_t(i)], 64.0 * kFp32Eps);
          } else if (w == "eye") {
            for (int i = 0; i < 3; ++i)
              expectNear(k, g[i], c.eye[size_t(i)], kFp32Eps * std::abs(c.eye[size_t(i)]));
          } else if (!std::isnan(d) && d < 1.0) {
            // The world point's error e, seen from the previous camera at its distance s there:
            // u = x / (2 hx s) + 1/2 moves by (e + |x / s| e) / (2 hx s), and |x / s| is
            // 2 hx |u - 1/2| (likewise for v with hy <= hx). Plus the projection's roundings.
            const CameraParams prev = moved(c);
            const Vec3 p = fx::ref::worldPosition(c, u, v, d);
            const auto uvPrev = fx::ref::screenUv(prev, p);
            const Vec3 rel = {p[0] - prev.eye[0], p[1] - prev.eye[1], p[2] - prev.eye[2]};
            const double s = prev.perspective ? -fx::ref::dot(rel, prev.back) : 1.0;
            const double hy = fx::ref::halfHeight(prev), hx = hy * prev.aspect;
            const double lever =
                1.0 + 2.0 * hx * (std::abs(uvPrev[0] - 0.5) + std::abs(uvPrev[1] - 0.5));
            const double tol = positionTol(c, u, v, d, true) / (2.0 * hy * s) * lever +
                               64.0 * kFp32Eps * (1.0 + std::abs(uvPrev[0]) + std::abs(uvPrev[1]));
            if (s > 0.0) {
              expectNear(k, g[0], uvPrev[0], tol);
              expectNear(k, g[1], uvPrev[1], tol);
            }
          } else {
            expectNear(k, g[0], g[0], 0.0);  // the sky: any finite value
          }
        }
      report(k);
    }
  });
}

}  // namespace

TEST_CASE("camera: helpers match the reference for a perspective camera") {
  checkCamera(lookingCamera());
}

TEST_CASE("camera: helpers match the reference for an infinite perspective camera") {
  checkCamera(infinitePerspective());
}

TEST_CASE("camera: helpers match the reference for an orthographic camera") {
  checkCamera(orthographic());
}

TEST_CASE("camera: the far plane, depths above 1, NaN and Inf give fx_far and finite positions") {
  for (const CameraParams& c : {lookingCamera(), infinitePerspective(), orthographic()}) {
    const float far = float(fx::ref::farValue(c));
    fx::test::forEachMode([&](PassMode mode) {
      const fx::Image depth = renderCamera("depth", c, mode);
      // Row 0 is the far plane; (2, 1), (3, 1) and (4, 1) hold 1.5, NaN and Inf.
      for (int x = 0; x < kProbeW; ++x) CHECK(depth.pixel(x, 0)[0] == far);
      for (int x : {2, 3, 4}) {
        CHECK(depth.pixel(x, 1)[0] == far);
        CHECK(depth.pixel(x, 1)[2] == 1.0f);
      }
      CHECK(depth.pixel(1, 1)[0] == doctest::Approx(c.znear).epsilon(1e-5));
      for (const std::string what : {"view", "world", "ray", "prev_uv"}) {
        const fx::Image out = renderCamera(what, c, mode);
        int nonFinite = 0;
        for (float v : out.rgba) nonFinite += std::isfinite(v) ? 0 : 1;
        CAPTURE(what);
        CHECK(nonFinite == 0);
      }
    });
  }
}
