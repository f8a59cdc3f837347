// ssao on the GPU in compute and fragment modes against tests/reference/ssao.h (the GTAO
// estimate in double precision, step for step) and against closed forms: planes are unoccluded,
// the crease of a 90-degree groove gives the estimator's analytic value (1/2 for the full
// hemisphere), the sky is unoccluded and finite, a 1-pixel camera move changes little, hard
// values stay contained, 1x1 and odd sizes work, and the scene pass renders normals for it.
// Scenes are ray cast here, in GL order (row 0 at the bottom, as the shaders index them), and
// given as imports: scene.depth (r32f window depth) and scene.normal (world-space normals, w = 1
// on geometry), with the camera's built-ins from tests/effects/camera_test_util.h.
#include "tests/reference/ssao.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/graph/plan_text.h"
#include "tests/effects/camera_test_util.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::CameraParams;
using fx::ref::ImageD;
using fx::ref::SsaoParams;
using fx::ref::Vec3;

const char* ssaoQualityName(int slices) {
  return slices == 2 ? "low" : slices == 4 ? "high" : slices == 8 ? "ultra" : "medium";
}

SsaoParams withQuality(SsaoParams p, const std::string& q) {
  p.slices = q == "low" ? 2 : q == "high" ? 4 : q == "ultra" ? 8 : 3;
  p.steps = q == "low" ? 3 : q == "high" ? 6 : q == "ultra" ? 8 : 4;
  return p;
}

std::string ssaoChainJson(const SsaoParams& p, const std::string& view = "ao") {
  return fx::test::oneEffectChain(
      "ssao",
      "\"radius\": " + std::to_string(p.radius) + ", \"falloff\": " + std::to_string(p.falloff) +
          ", \"strength\": " + std::to_string(p.strength) + ", \"quality\": \"" +
          ssaoQualityName(p.slices) + "\", \"max_radius_px\": " + std::to_string(p.maxRadiusPx) +
          ", \"denoise\": " + std::to_string(p.denoise) + ", \"view\": \"" + view +
          "\", \"resolution\": \"" + (p.half ? "half" : "full") + "\"");
}

fx::effect::ExpandedChain expandSsao(const SsaoParams& p, const std::string& view = "ao",
                                     bool fp32 = true) {
  auto chain = fx::test::chainFromText(
      ssaoChainJson(p, view), fp32 ? fx::test::fp32Options() : fx::effect::ExpandOptions{});
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return chain.value();
}

// A half-space: points p with dot(n, p - q) <= 0 are solid; n is the outward unit normal.
struct HalfSpace {
  Vec3 q, n;
};

// A scene in GL order: window depth (channel 0) and world normal (w = 1 on geometry), as a
// camera sees the union of the half-spaces (the nearest entry along each pixel's ray).
struct SsaoScene {
  CameraParams cam;
  ImageD depth, normal;
};

SsaoScene rayCast(const CameraParams& cam, int w, int h, const std::vector<HalfSpace>& solids) {
  SsaoScene s{cam, ImageD(w, h), ImageD(w, h)};
  const double hy = fx::ref::halfHeight(cam), hx = hy * cam.aspect;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double sx = (2.0 * (x + 0.5) / w - 1.0) * hx, sy = (2.0 * (y + 0.5) / h - 1.0) * hy;
      // The ray in view space, then in world space through the camera's axes.
      const Vec3 o = cam.perspective ? Vec3{0, 0, 0} : Vec3{sx, sy, 0};
      const Vec3 d = cam.perspective ? Vec3{sx, sy, -1} : Vec3{0, 0, -1};
      const Vec3 ow = fx::ref::toWorld(cam, o);
      const Vec3 dw = fx::ref::add(fx::ref::toWorld(cam, d), fx::ref::scale(cam.eye, -1.0));
      double best = INFINITY;
      Vec3 bn{0, 0, 0};
      for (const HalfSpace& hs : solids) {
        const double den = fx::ref::dot(hs.n, dw);
        if (!(den < 0.0)) continue;  // only entries, from outside
        const double t = fx::ref::dot(hs.n, fx::ref::add(hs.q, fx::ref::scale(ow, -1.0))) / den;
        if (t > 0 && t < best) best = t, bn = hs.n;
      }
      // The view distance along -z is t for both kinds of camera (d's z is -1).
      const double z = best;
      if (std::isfinite(z) && z < fx::ref::farValue(cam)) {
        // Rounded to float as the GPU holds them, so the reference starts from the same numbers.
        s.depth.at(x, y, 0) = double(float(fx::ref::windowDepth(cam, z)));
        for (int c = 0; c < 3; ++c) s.normal.at(x, y, c) = double(float(bn[size_t(c)]));
        s.normal.at(x, y, 3) = 1.0;
      } else {
        s.depth.at(x, y, 0) = 1.0;
      }
    }
  return s;
}

// GL order <-> the images the executor takes (top row first).
fx::Image toImage(const ImageD& gl) {
  const ImageD img = fx::ref::flipY(gl);
  fx::Image out = fx::test::flatImage(img.width, img.height, 0);
  for (size_t k = 0; k < img.rgba.size(); ++k) out.rgba[k] = float(img.rgba[k]);
  return out;
}

// The blue noise as fx_blue_noise reads it at GL pixel (x, y): the file's row 63 - y.
const fx::ref::SsaoNoise& blueNoise() {
  static const fx::ref::SsaoNoise noise = [] {
    auto img =
        fx::loadImage(fx::test::repoPath("effects/common/blue_noise.png"), fx::ColorSpace::raw);
    REQUIRE_MESSAGE(img.ok(), fx::errorText(img));
    const fx::Image tex = img.value();
    return fx::ref::SsaoNoise([tex](int x, int y) {
      const float* t = tex.pixel(x & 63, 63 - (y & 63));
      std::array<double, 4> r{};
      for (int c = 0; c < 4; ++c) r[size_t(c)] = (std::round(t[c] * 255.0) + 0.5) / 256.0;
      return r;
    });
  }();
  return noise;
}

// Renders the chain over the scene (colour: `color`, in image order) and returns the output in
// GL order.
ImageD renderSsao(const fx::effect::ExpandedChain& expanded, const SsaoScene& s,
                  const fx::Image& color, PassMode mode) {
  const fx::Image depth = toImage(s.depth), normal = toImage(s.normal);
  fx::test::SceneImports scene;
  scene.depth = &depth, scene.normal = &normal;
  return fx::ref::toGlOrder(
      fx::test::renderWithScene(expanded, color, scene, mode, fx::test::cameraInputs(s.cam, s.cam))
          .output);
}

ImageD renderAo(const SsaoParams& p, const SsaoScene& s, PassMode mode) {
  return renderSsao(expandSsao(p), s,
                    fx::test::flatImage(s.depth.width, s.depth.height, 1, 1, 1, 1), mode);
}

CameraParams ssaoCamera(int w, int h) {
  CameraParams c;
  c.aspect = double(w) / h;
  return c;
}

// An orthographic camera 8 m high, looking down -z from the origin.
CameraParams ortho(int w, int h) {
  CameraParams c;
  c.perspective = false;
  c.ymag = 4.0;
  c.aspect = double(w) / h;
  return c;
}

// The groove: two half-spaces meeting at 90 degrees along the vertical line x = cx, z = -10,
// each face at 45 degrees to the view axis, so the camera looks into the corner.
std::vector<HalfSpace> groove(double cx) {
  const double s = std::sqrt(0.5);
  return {{{cx, 0, -10}, {s, 0, s}}, {{cx, 0, -10}, {-s, 0, s}}};
}

const HalfSpace kFacing{{0, 0, -5}, {0, 0, 1}};
const HalfSpace kFloor{{0, -1, 0}, {0, 1, 0}};

bool printErrors() { return std::getenv("FX_EFFECT_ERRORS") != nullptr; }

// Checks that channel 0 of `out` lies within [lo, hi] (channel 0) to `tol` at every pixel,
// naming the first few that do not, and returns the largest excess.
double checkWithin(const ImageD& out, const ImageD& lo, const ImageD& hi, double tol) {
  int bad = 0;
  double worst = 0.0;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const double g = out.at(x, y, 0);
      const double e = std::max(lo.at(x, y, 0) - g, g - hi.at(x, y, 0));
      worst = std::max(worst, e);
      if (!(e <= tol) && ++bad <= 3)
        MESSAGE(x << ", " << y << ": gpu " << g << ", reference " << lo.at(x, y, 0) << " .. "
                  << hi.at(x, y, 0));
    }
  CHECK(bad == 0);
  return worst;
}

}  // namespace

TEST_CASE("ssao: the GPU is the reference's GTAO estimate, raw and denoised, at every quality") {
  // The reference does what the shaders do in double precision. fp32 moves a position by about
  // 1e-7 relative and an angle by at most sqrt(2 * 1e-7) = 5e-4 rad (acos next to 1), which
  // moves a slice's visibility by its derivative, at most 1, times that: 2e-3 covers it with
  // the denoise's normalised average adding nothing (measured: 1e-4).
  const int w = 96, h = 64;
  std::vector<SsaoScene> scenes;
  scenes.push_back(rayCast(ssaoCamera(w, h), w, h, {kFloor, groove(0.3)[0], groove(0.3)[1]}));
  scenes.push_back(rayCast(ortho(w, h), w, h, groove(0.05)));
  for (const std::string q : {"low", "medium", "high", "ultra"})
    for (int denoise : {0, 3}) {
      SsaoParams p = withQuality(SsaoParams{}, q);
      p.denoise = denoise, p.radius = 1.5;
      for (size_t k = 0; k < scenes.size(); ++k) {
        CAPTURE(q);
        CAPTURE(denoise);
        CAPTURE(k);
        const fx::ref::SsaoResult ref =
            fx::ref::ssao(scenes[k].cam, scenes[k].depth, scenes[k].normal, p, blueNoise());
        fx::test::forEachMode([&](PassMode mode) {
          const double worst = checkWithin(renderAo(p, scenes[k], mode), ref.lo, ref.hi, 2e-3);
          if (printErrors()) MESSAGE(q << " denoise " << denoise << ": worst " << worst);
        });
      }
    }
}

TEST_CASE(
    "ssao: half resolution is the reference's half-resolution estimate, denoised, upsampled") {
  // The same estimator at pixel 2p for every half-resolution texel p, the same denoise on the
  // half-resolution image, then apply.glsl's depth-aware upsample, all in double precision: the
  // full-resolution test's 2e-3 covers fp32 and the fp16 depths the weights compare (an fp16
  // depth is off by 5e-4 relative, 1.2e-2 of the weight's 4% scale: a weight moves by 1%, and
  // the visibility, an average of values within 1 of each other, by less than that times the
  // share of taps on the other side of an edge). Sizes are odd so the last column and row of
  // pixels have no texel of their own.
  const int w = 97, h = 65;
  std::vector<SsaoScene> scenes;
  scenes.push_back(rayCast(ssaoCamera(w, h), w, h, {kFloor, groove(0.3)[0], groove(0.3)[1]}));
  scenes.push_back(rayCast(ortho(w, h), w, h, groove(0.05)));
  for (const std::string q : {"low", "medium"})
    for (int denoise : {0, 2}) {
      SsaoParams p = withQuality(SsaoParams{}, q);
      p.denoise = denoise, p.radius = 1.5, p.half = true;
      for (size_t k = 0; k < scenes.size(); ++k) {
        CAPTURE(q);
        CAPTURE(denoise);
        CAPTURE(k);
        const ImageD ref = fx::ref::ssaoHalfVisibility(scenes[k].cam, scenes[k].depth,
                                                       scenes[k].normal, p, blueNoise());
        fx::test::forEachMode([&](PassMode mode) {
          const double worst = checkWithin(renderAo(p, scenes[k], mode), ref, ref, 2e-3);
          if (printErrors()) MESSAGE(q << " half, denoise " << denoise << ": worst " << worst);
        });
      }
    }
}

TEST_CASE("ssao: half resolution stays close to full resolution and keeps planes unoccluded") {
  // Against full resolution on the groove scene (medium, the default denoise), half resolution
  // differs where the texels' estimates stand in for their neighbours: a mean error below 0.02
  // (measured 0.0087 in both modes) and no NaN; on a plane facing the camera both are 1 within the
  // facing test's bound for 3 slices (3e-4) plus fp32.
  const int w = 96, h = 64;
  const SsaoScene groove3 =
      rayCast(ssaoCamera(w, h), w, h, {kFloor, groove(0.3)[0], groove(0.3)[1]});
  const SsaoScene facing = rayCast(ssaoCamera(w, h), w, h, {kFacing});
  SsaoParams full = SsaoParams{}, half = SsaoParams{};
  full.radius = half.radius = 1.5;
  half.half = true;
  fx::test::forEachMode([&](PassMode mode) {
    const ImageD a = renderAo(full, groove3, mode), b = renderAo(half, groove3, mode);
    double sum = 0.0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) sum += std::abs(a.at(x, y, 0) - b.at(x, y, 0));
    CHECK(fx::test::countNonFinite(b) == 0);
    CHECK(sum / (w * h) < 0.02);
    if (printErrors()) MESSAGE("half against full: mean " << sum / (w * h));
    const ImageD f = renderAo(half, facing, mode);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) CHECK(std::abs(f.at(x, y, 0) - 1.0) <= 5e-4);
  });
}

// The unoccluded visibility of S evenly spaced slices at angle a between normal and view vector,
// its worst deviation from 1 over the slices' rotation: each slice adds
// cos a + sin a cos(psi) atan(tan a cos(psi)) (its |pn| (cos n + n sin n)), whose mean over psi
// is 1.
double sliceError(int slices, double a) {
  const double pi = std::acos(-1.0);
  double worst = 0.0;
  for (int r = 0; r < 200; ++r) {
    double sum = 0.0;
    for (int k = 0; k < slices; ++k) {
      const double psi = (k + r / 200.0) * pi / slices;
      sum += std::cos(a) + std::sin(a) * std::cos(psi) * std::atan(std::tan(a) * std::cos(psi));
    }
    worst = std::max(worst, std::abs(sum / slices - 1.0));
  }
  return worst;
}

TEST_CASE("ssao: a plane facing the camera and a floor seen at a grazing angle are unoccluded") {
  // Every sample lies on the plane and in its slice (depth is filtered bilinearly, exact for a
  // plane), so every horizon is the tangent plane and each slice adds |pn| (cos n + n sin n);
  // over all slice angles around the view vector that averages to 1 exactly, and over S evenly
  // spaced ones it is off by sliceError (1.5e-2 for S = 2 at the facing plane's corners, where
  // the angle is atan(tan(0.4) sqrt(1 + aspect^2)), 3e-4 for S = 3). So the facing plane is 1
  // within that and 1e-4 for fp32 everywhere. The floor's grazing pixels (a up to 90 degrees) make
  // a single pixel's slices off by up to 20% at low quality (pi/4 to 1.11 at 90 degrees); the
  // blue-noise rotation and the denoise average that out, but the clamp at 1 cuts the overshoot, a
  // bias: the floor's mean stays within 0.04 of 1 at low (measured 0.032) and 0.015 above (measured
  // 0.011, 0.005, 0.001), and no pixel is below 0.85.
  const int w = 80, h = 48;
  for (const std::string q : {"low", "medium", "high", "ultra"}) {
    CAPTURE(q);
    const SsaoParams p = withQuality(SsaoParams{}, q);
    const SsaoScene facing = rayCast(ssaoCamera(w, h), w, h, {kFacing});
    const SsaoScene floor = rayCast(ssaoCamera(w, h), w, h, {kFloor});
    fx::test::forEachMode([&](PassMode mode) {
      const ImageD a = renderAo(p, facing, mode), b = renderAo(p, floor, mode);
      double worstA = 0.0, sumB = 0.0, minB = 1.0;
      int floorPixels = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          worstA = std::max(worstA, std::abs(a.at(x, y, 0) - 1.0));
          if (floor.depth.at(x, y, 0) < 1.0) {
            sumB += b.at(x, y, 0), ++floorPixels;
            minB = std::min(minB, b.at(x, y, 0));
          } else {
            CHECK(b.at(x, y, 0) == 1.0);  // the sky
          }
        }
      const double corner = std::atan(std::tan(0.4) * std::hypot(1.0, double(w) / h));
      CHECK(worstA <= sliceError(p.slices, corner) + 1e-4);
      CHECK(std::abs(sumB / floorPixels - 1.0) <= (p.slices == 2 ? 0.04 : 0.015));
      CHECK(minB >= 0.85);
      if (printErrors())
        MESSAGE(q << ": facing worst " << worstA << ", floor mean " << sumB / floorPixels << " min "
                  << minB);
    });
  }
}

TEST_CASE("ssao: the crease of a 90-degree groove gives the estimator's analytic value") {
  // An orthographic camera looks into a groove whose crease runs through the centres of column
  // 48. A point on the crease sees the other face as a plane through itself, so in every slice
  // that side's horizon is the line where the slice cuts that face, at any distance, and the
  // other side's is its own tangent plane: each slice's visibility is the closed form of the
  // paper's equation 10 with those horizons, and their mean over all slice angles is 1/2 (the
  // face through the point hides half of the cosine-weighted hemisphere of a normal
  // perpendicular to it). The samples are pixel centres a little off the slice, which lowers a
  // horizon by at most about 0.5 px / 16 px (the nearest full-weight samples): 0.01 in
  // visibility. At ultra (8 slices) the mean over the slices is 1/2 within 0.03.
  const int w = 97, h = 64;
  const CameraParams cam = ortho(w, h);
  const double px = 2.0 * cam.ymag / h;  // metres per pixel
  const double cx = -cam.ymag * cam.aspect + 48.5 * px;
  const SsaoScene s = rayCast(cam, w, h, groove(cx));
  for (const std::string q : {"medium", "ultra"}) {
    SsaoParams p = withQuality(SsaoParams{}, q);
    p.denoise = 0, p.radius = 2.0;
    CAPTURE(q);
    fx::test::forEachMode([&](PassMode mode) {
      const ImageD out = renderAo(p, s, mode);
      const double pi = std::acos(-1.0);
      for (int y = 8; y < h - 8; ++y) {
        // Face A's normal (the crease column is on face A, whose entry is nearer by rounding)
        // and the view vector +z: the closed form per slice, as the shader parametrises it.
        const std::array<double, 4> noise = blueNoise()(48, y);
        double want = 0.0;
        const Vec3 n = {s.normal.at(48, y, 0), 0.0, s.normal.at(48, y, 2)};
        for (int k = 0; k < p.slices; ++k) {
          const double phi = (k + noise[0]) * pi / p.slices, ox = std::cos(phi);
          // The slice plane is spanned by (cos, sin, 0) and +z; n projects to (n.x cos, n.z).
          const double pnLen = std::hypot(n[0] * ox, n[2]);
          const double nang = std::atan2(n[0] * ox, n[2]);
          // The other face's line in the slice: direction (cos, sin, t) with the face's
          // equation n_B . dir = 0, n_B = (-n.x, 0, n.z): t = n.x cos / n.z along +omega.
          const double t = n[0] * ox / n[2];
          const double along = std::atan2(1.0, std::abs(t));  // angle of +omega's line from +z
          const double hPos = n[0] * ox < 0 ? nang + pi / 2 : along;
          const double hNeg = n[0] * ox < 0 ? -along : nang - pi / 2;
          const double cPos = std::cos(hPos), cNeg = std::cos(hNeg);
          want += pnLen *
                  fx::ref::ssao_detail::arcPair(nang, pnLen > 0 ? n[2] / pnLen : 1.0, cPos, cNeg);
        }
        want /= p.slices;
        CAPTURE(y);
        CHECK(std::abs(out.at(48, y, 0) - want) <= 0.01);
        if (q == "ultra") CHECK(std::abs(out.at(48, y, 0) - 0.5) <= 0.03);
      }
      // Farther from the crease than the radius along a face, nothing is within reach: the
      // unoccluded slice sum, 1 within the harmonic error of the facing-plane test at 45
      // degrees (sin tan^3 / 24 = 0.03 for 2 slices; less for 3 and 8).
      for (int x : {2, 94}) CHECK(std::abs(out.at(x, h / 2, 0) - 1.0) <= 0.03);
    });
  }
}

TEST_CASE("ssao: the sky and the far plane are unoccluded and finite; strength 0 is identity") {
  // Nothing drawn (window depth 1), an infinite far plane with depths just below 1, NaN and Inf
  // depth: AO 1 exactly, so the colour passes through bit for bit; strength 0 too.
  const int w = 40, h = 40;
  const fx::Image color = fx::test::withHardValues(fx::test::noiseImage(w, h, 3, -0.5f, 4.0f));
  SsaoScene sky{ssaoCamera(w, h), ImageD(w, h), ImageD(w, h)};
  for (double& v : sky.depth.rgba) v = 1.0;
  sky.depth.at(3, 3, 0) = NAN, sky.depth.at(7, 9, 0) = INFINITY;
  CameraParams inf = ssaoCamera(w, h);
  inf.zfar = 0.0;
  SsaoScene far = rayCast(inf, w, h, {kFacing});
  for (double& v : far.depth.rgba) v = v > 0.0 ? 1.0 - 1e-7 : v;
  SsaoParams off;
  off.strength = 0.0;
  const SsaoScene floor = rayCast(ssaoCamera(w, h), w, h, {kFloor, kFacing});
  for (bool fp32 : {true, false})
    fx::test::forEachMode([&](PassMode mode) {
      CAPTURE(fp32);
      for (const SsaoScene* s : {&sky, &far}) {
        const ImageD out = renderSsao(expandSsao(SsaoParams{}, "image", fp32), *s, color, mode);
        CHECK(fx::test::checkNear(toImage(out), fx::ref::toDouble(color), 0.0, 0.0, "sky") == 0);
      }
      const ImageD out = renderSsao(expandSsao(off, "image", fp32), floor, color, mode);
      CHECK(fx::test::checkNear(toImage(out), fx::ref::toDouble(color), 0.0, 0.0, "off") == 0);
    });
}

TEST_CASE("ssao: NaN, Inf and extreme depths and normals stay finite; bad colour passes") {
  const int w = 48, h = 40;
  const fx::Image color = fx::test::withHardValues(fx::test::noiseImage(w, h, 5, -0.5f, 4.0f));
  SsaoScene s = rayCast(ssaoCamera(w, h), w, h, {kFloor, groove(0.0)[0], groove(0.0)[1]});
  s.depth.at(10, 10, 0) = NAN, s.depth.at(20, 12, 0) = INFINITY, s.depth.at(30, 5, 0) = -INFINITY;
  s.depth.at(5, 20, 0) = 1e6, s.depth.at(15, 25, 0) = -3.0, s.depth.at(25, 30, 0) = 0.0;
  s.normal.at(11, 11, 0) = NAN, s.normal.at(21, 13, 1) = INFINITY, s.normal.at(31, 6, 2) = 0.0;
  s.normal.at(31, 6, 0) = s.normal.at(31, 6, 1) = 0.0, s.normal.at(6, 21, 3) = 0.0;
  for (bool fp32 : {true, false})
    fx::test::forEachMode([&](PassMode mode) {
      CAPTURE(fp32);
      CHECK(fx::test::countNonFinite(
                renderSsao(expandSsao(SsaoParams{}, "ao", fp32), s, color, mode)) == 0);
      const fx::Image out =
          toImage(renderSsao(expandSsao(SsaoParams{}, "image", fp32), s, color, mode));
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 4; ++c) {
            const float in = color.pixel(x, y)[c], o = out.pixel(x, y)[c];
            if (std::isfinite(in))
              CHECK_MESSAGE(std::isfinite(o), x << ", " << y << " c" << c);
            else
              CHECK(std::isnan(in) == std::isnan(o));
          }
    });
}

TEST_CASE("ssao: 1x1 and odd sizes") {
  // A plane facing the camera: 1 within the facing test's 5e-3, with no NaN, however the
  // samples clamp at the borders.
  for (const auto& item : {std::pair{1, 1}, {1, 3}, {3, 1}, {2, 2}, {37, 23}, {5, 64}, {130, 7}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    CAPTURE(w);
    CAPTURE(h);
    const SsaoScene s = rayCast(ssaoCamera(w, h), w, h, {kFacing});
    for (bool half : {false, true}) {
      CAPTURE(half);
      SsaoParams p;
      p.half = half;
      fx::test::forEachMode([&](PassMode mode) {
        const ImageD out = renderAo(p, s, mode);
        CHECK(fx::test::countNonFinite(out) == 0);
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) CHECK(std::abs(out.at(x, y, 0) - 1.0) <= 5e-3);
      });
    }
  }
}

TEST_CASE("ssao: a 1-pixel camera move changes the occlusion little (bounded flicker)") {
  // The noise is fixed to the screen, so a camera moving by one pixel gives every surface point
  // another slice rotation: the raw estimate changes by the slices' spread, the denoise
  // averages it. An orthographic camera moving by exactly one pixel shows the same scene one
  // pixel over, so frame B at x is compared with frame A at x + 1. Bound: mean change at most
  // 2e-3, and no pixel more than 0.02 (measured: 1.1e-4 and 4.5e-3).
  const int w = 96, h = 64;
  CameraParams a = ortho(w, h), b = a;
  b.eye[0] += 2.0 * a.ymag / h;
  std::vector<HalfSpace> solids = groove(0.1);
  solids.push_back({{0, -2.5, 0}, {0, 1, 0}});
  const SsaoScene sa = rayCast(a, w, h, solids), sb = rayCast(b, w, h, solids);
  const SsaoParams p;
  fx::test::forEachMode([&](PassMode mode) {
    const ImageD ra = renderAo(p, sa, mode), rb = renderAo(p, sb, mode);
    double sum = 0.0, worst = 0.0;
    int n = 0;
    for (int y = 4; y < h - 4; ++y)
      for (int x = 4; x < w - 5; ++x) {
        const double d = std::abs(rb.at(x, y, 0) - ra.at(x + 1, y, 0));
        sum += d, ++n, worst = std::max(worst, d);
      }
    CHECK(sum / n <= 2e-3);
    CHECK(worst <= 0.02);
    if (printErrors()) MESSAGE("1-px move: mean " << sum / n << ", worst " << worst);
  });
}

TEST_CASE("ssao: the scene renders depth and normals for it, and no velocity; the plan shows it") {
  fx::effect::ExpandOptions o;
  o.scenePass = true;
  auto chain = fx::test::chainFromText(fx::test::oneEffectChain("ssao", ""), o);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  auto plan = fx::graph::compile(chain.value().graph, {64, 36});
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  CHECK(plan.value().sceneBuffers ==
        std::vector<std::string>{"scene.color", "scene.depth", "scene.normal"});
  CHECK(fx::graph::planToText(plan.value())
            .find("scene buffers: scene.color, scene.depth, scene.normal") != std::string::npos);
}
