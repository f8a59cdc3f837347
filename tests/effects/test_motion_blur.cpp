// motion_blur against tests/reference/motion_blur.h and against the analytic box blur, on the GPU
// in compute and fragment modes, with scene.velocity and scene.depth given as imports.
#include "tests/reference/motion_blur.h"

#include <algorithm>
#include <string>
#include <vector>

#include "tests/effects/camera_test_util.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::ref::MotionBlurParams;

const char* motionBlurQualityName(int samples) {
  return samples == 6 ? "low" : samples == 16 ? "high" : samples == 32 ? "ultra" : "medium";
}

std::string motionBlurChainJson(const MotionBlurParams& p, bool animated = false) {
  return fx::test::oneEffectChain(
      "motion_blur", "\"shutter\": " + std::to_string(p.shutter) +
                         ", \"max_blur\": " + std::to_string(p.maxBlur) + ", \"quality\": \"" +
                         motionBlurQualityName(p.samples) +
                         "\", \"depth_softness\": " + std::to_string(p.depthSoftness) +
                         ", \"animated_noise\": " + (animated ? "true" : "false"));
}

struct BlurScene {
  fx::Image color, velocity, depth;
};

using fx::test::flatImage;

// Window depth of view distance z for the test camera's planes (0.1, 100), which
// MotionBlurParams's nearPlane and farPlane are.
float windowDepth(double z) {
  const double n = 0.1, f = 100.0;
  return float(0.5 * ((f + n - 2.0 * n * f / z) / (f - n)) + 0.5);
}

// Renders `frames` frames (the last is compared) of the chain with the scene's three buffers
// as imports, in `mode`.
fx::test::RenderResult renderMotionBlur(const fx::effect::ExpandedChain& expanded,
                                        const BlurScene& s, PassMode mode, int frames = 1) {
  // The camera a scene would set: fx_linear_depth reads the projection (a glTF perspective
  // camera with the planes 0.1 and 100 of windowDepth above), and still, so that the previous
  // frame's matrices are this frame's.
  fx::ref::CameraParams camera;
  camera.aspect = double(s.color.width) / s.color.height;
  const fx::gl::FrameInputs in = fx::test::cameraInputs(camera, camera);
  return fx::test::renderWithScene(expanded, s.color, {&s.depth, &s.velocity}, mode, in, frames);
}

// The GPU against the reference in each mode (fp32 intermediates): every pixel that is not
// fragile within its tolerance. Returns nothing; `more` sees each render.
template <class More>
void checkReference(const BlurScene& s, const MotionBlurParams& p, const std::string& what,
                    More&& more) {
  auto chain = fx::test::chainFromText(motionBlurChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  const fx::ref::MotionBlurResult ref = fx::ref::motionBlur(
      fx::ref::toDouble(s.color), fx::ref::toDouble(s.velocity), fx::ref::toDouble(s.depth), p);
  CHECK(ref.fragileCount * 50 <= s.color.width * s.color.height);
  fx::test::forEachMode([&](PassMode mode) {
    const fx::test::RenderResult r = renderMotionBlur(chain.value(), s, mode);
    int bad = 0;
    double worst = 0.0;
    for (int y = 0; y < s.color.height; ++y)
      for (int x = 0; x < s.color.width; ++x) {
        const size_t k = size_t(y) * size_t(s.color.width) + size_t(x);
        if (ref.fragile[k]) continue;
        for (int c = 0; c < 4; ++c) {
          const double e = std::abs(double(r.output.pixel(x, y)[c]) - ref.output.at(x, y, c));
          if (!(e <= ref.tol[k])) {
            if (bad++ < 5)
              MESSAGE(what << " " << fx::test::modeName(mode) << " (" << x << ", " << y << ") c"
                           << c << ": gpu " << r.output.pixel(x, y)[c] << " ref "
                           << ref.output.at(x, y, c) << " tol " << ref.tol[k]);
          }
          worst = std::max(worst, e);
        }
      }
    if (std::getenv("FX_EFFECT_ERRORS")) MESSAGE(what << ": max abs " << worst);
    CHECK_MESSAGE(bad == 0, what << " " << fx::test::modeName(mode));
    more(mode, r);
  });
}

// A uniform field: every pixel moves by `v` pixels per frame at view depth 5.
BlurScene uniformScene(const fx::Image& color, double vx, double vy) {
  BlurScene s{color, flatImage(color.width, color.height, float(vx), float(vy)),
              flatImage(color.width, color.height, windowDepth(5.0))};
  return s;
}

// Channel c of column x is 1 right of the edge at column 20 + 4c, 0 left of it: a vertical edge
// per channel, different columns so that the channels are independent.
fx::Image edges(int w, int h) {
  fx::Image img = flatImage(w, h, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) img.pixel(x, y)[c] = x >= 20 + 4 * c ? 1.0f : 0.0f;
  return img;
}

// The box blur of edges() along the half-vector (hx, hy) of length R, at pixel x, channel c:
// the fraction of offsets s in [-1, 1] for which floor(x + 0.5 + s hx) >= edge.
double boxOfEdge(int x, int c, double hx) {
  const double edge = 20 + 4 * c, centre = x + 0.5;
  if (hx == 0.0) return centre >= edge ? 1.0 : 0.0;
  const double s0 = (edge - centre) / std::abs(hx);  // the offset where the edge is crossed
  return std::clamp((1.0 - s0) / 2.0, 0.0, 1.0);
}

}  // namespace

TEST_CASE("motion_blur: zero velocity is the identity, exactly, in both modes") {
  for (int samples : {6, 32}) {
    MotionBlurParams p;
    p.samples = samples;
    p.shutter = 1.0;
    auto chain = fx::test::chainFromText(motionBlurChainJson(p));
    REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
    BlurScene s{fx::test::noiseImage(45, 29, 3, -1.0f, 8.0f), flatImage(45, 29, 0.0f),
                fx::test::noiseImage(45, 29, 4)};
    // A velocity below half a pixel each way after the shutter is no blur either.
    for (float v : {0.0f, 0.9f}) {
      s.velocity = flatImage(45, 29, v, -v);
      fx::test::forEachMode([&](PassMode mode) {
        const fx::test::RenderResult r = renderMotionBlur(chain.value(), s, mode);
        CHECK(r.passes.size() == 5);
        const fx::test::Diff d = fx::test::compare(
            r.output, [&](int x, int y, int c) { return double(r.input.pixel(x, y)[c]); });
        CHECK(d.maxAbs == 0.0);
      });
    }
  }
}

TEST_CASE("motion_blur: a uniform velocity is the box blur along it (reference and analytic)") {
  // Stratified sampling bound: the gather's n samples lie one in each of n equal strata of the
  // segment [-R, R] (with one jitter for all), and every weight is 1 in a uniform field, so the
  // result is the mean of g(s_i), g(s) = colour at floor(centre + s h / R). The box blur is the
  // mean of g over the segment, i.e. the mean over strata of g's mean there, and each sample is
  // within the oscillation of g on its stratum of that mean. So |result - box| <= TV(g) / n. On
  // one edge of height 1, TV = 1: the bound is 1 / n (plus fp32, 1e-5).
  const fx::Image color = edges(64, 12);
  struct Case {
    double vx, vy;
    int samples;
  };
  for (const Case& k : {Case{24.0, 0.0, 10}, Case{-20.0, 12.0, 32}, Case{13.0, -5.0, 6}}) {
    MotionBlurParams p;
    p.samples = k.samples;
    const BlurScene s = uniformScene(color, k.vx, k.vy);
    const double hx = k.vx * 0.5 * p.shutter;
    const std::string what = "uniform (" + std::to_string(k.vx) + ", " + std::to_string(k.vy) + ")";
    checkReference(s, p, what, [&](PassMode, const fx::test::RenderResult& r) {
      double worst = 0.0;
      for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 64; ++x)
          for (int c = 0; c < 4; ++c)
            worst = std::max(worst, std::abs(r.output.pixel(x, y)[c] - boxOfEdge(x, c, hx)));
      CHECK_MESSAGE(worst <= 1.0 / k.samples + 1e-5, what << ": " << worst);
    });
  }
}

TEST_CASE("motion_blur: velocities past max_blur clamp to it, direction kept") {
  // 400 pixels per frame at shutter 0.5 is a half-vector of 100: clamped to 16, the box is 32
  // pixels wide, and the analytic bound of the uniform case holds for R = 16.
  MotionBlurParams p;
  p.maxBlur = 16;
  p.samples = 32;
  const BlurScene s = uniformScene(edges(64, 9), 400.0, 0.0);
  checkReference(s, p, "clamped", [&](PassMode, const fx::test::RenderResult& r) {
    double worst = 0.0;
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(r.output.pixel(x, 4)[c] - boxOfEdge(x, c, 16.0)));
    CHECK(worst <= 1.0 / 32 + 1e-5);
    // An unclamped blur of 100 would be far from the clamped ramp at the edge's foot.
    CHECK(std::abs(r.output.pixel(8, 4)[0] - boxOfEdge(8, 0, 100.0)) > 0.2);
  });
}

TEST_CASE("motion_blur: a moving object blurs, the still background stays sharp past its reach") {
  // A textured square at view depth 2 moving right at 16 pixels per frame (a half-vector of 4)
  // over a still, textured background at depth 20.
  const int w = 72, h = 40;
  BlurScene s{fx::test::noiseImage(w, h, 7, 0.0f, 2.0f), flatImage(w, h, 0.0f),
              flatImage(w, h, windowDepth(20))};
  auto inObject = [](int x, int y) { return x >= 28 && x < 44 && y >= 12 && y < 28; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (inObject(x, y)) {
        s.velocity.pixel(x, y)[0] = 16.0f;
        s.depth.pixel(x, y)[0] = windowDepth(2.0);
      }
  MotionBlurParams p;
  checkReference(s, p, "object", [&](PassMode, const fx::test::RenderResult& r) {
    auto same = [&](int x, int y) {
      for (int c = 0; c < 4; ++c)
        if (r.output.pixel(x, y)[c] != r.input.pixel(x, y)[c]) return false;
      return true;
    };
    int changedInside = 0, inside = 0, sharp = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        // The object reaches 4 pixels (+ the half-pixel edge of the weights) left and right.
        const bool beyond = y < 12 || y >= 28 || x < 28 - 5 || x >= 44 + 5;
        if (beyond) {
          sharp += same(x, y);
          CHECK_MESSAGE(same(x, y), "background changed at " << x << ", " << y);
        } else if (inObject(x, y)) {
          ++inside;
          changedInside += !same(x, y);
        }
      }
    CHECK(sharp > 0);
    CHECK(changedInside * 10 >= inside * 9);  // the object's texture is blurred
    // It smears over the background next to it: within 2 pixels, at least 3 of the 10 strata
    // of [-4, 4] lie wholly on the object.
    for (int y = 12; y < 28; ++y)
      for (int x : {26, 27, 44, 45})
        CHECK_MESSAGE(!same(x, y), "not blurred at " << x << ", " << y);
  });
}

TEST_CASE(
    "motion_blur: the fast path differs from the weighted gather only in the last half pixel") {
  // Half-vectors of lengths 5.5 to 6 (all different) in turning directions and noisy depths: every
  // tile takes the fast path (min |h| >= reach - 1/2). The weighted gather gives every sample at
  // offset d <= reach - 1/2 the weight 1 there too, so the two differ only by the samples beyond:
  // |fast - full| <= (number of samples with |t| reach > reach - 1/2) / n * max |C_Y - C_X|.
  const int w = 40, h = 24;
  BlurScene s{fx::test::noiseImage(w, h, 21, 0.0f, 1.0f), flatImage(w, h, 0.0f),
              fx::test::noiseImage(w, h, 22, 0.9f, 0.999f)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Every length differs (by >= 1e-3), so the longest is unambiguous in fp32 as well.
      const double a = 0.05 * x + 0.03 * y, len = 11.0 + double(y * w + x) / (w * h);
      s.velocity.pixel(x, y)[0] = float(len * std::cos(a));
      s.velocity.pixel(x, y)[1] = float(len * std::sin(a));
    }
  MotionBlurParams p;
  checkReference(s, p, "fast path", [](PassMode, const fx::test::RenderResult&) {});
  const auto col = fx::ref::toDouble(s.color), vel = fx::ref::toDouble(s.velocity),
             dep = fx::ref::toDouble(s.depth);
  const fx::ref::MotionBlurResult fast = fx::ref::motionBlur(col, vel, dep, p);
  p.fastPath = false;
  const fx::ref::MotionBlurResult full = fx::ref::motionBlur(col, vel, dep, p);
  // reach <= 6 and n = 10: |t| > 1 - 0.5 / 5.5 holds for at most the outermost sample each way.
  double worst = 0.0, differs = 0.0;
  for (size_t k = 0; k < fast.output.rgba.size(); ++k) {
    worst = std::max(worst, std::abs(fast.output.rgba[k] - full.output.rgba[k]));
    differs += fast.output.rgba[k] != full.output.rgba[k];
  }
  CHECK(worst <= 2.0 / 10 * 1.0);
  CHECK(differs > 0);  // the fast path was taken
}

TEST_CASE("motion_blur: native rgba16f intermediates give the same box blur") {
  // Half-vectors of 6 and 3 and window depths are the pack pass's only fp16 values: the halves
  // are exact, and a uniform depth rounds to one value, so f = 1/2 exactly and the bound of the
  // fp32 case holds unchanged.
  MotionBlurParams p;
  auto chain = fx::test::chainFromText(motionBlurChainJson(p));
  REQUIRE(chain.ok());
  const BlurScene s = uniformScene(edges(48, 10), 24.0, 12.0);
  fx::test::forEachMode([&](PassMode mode) {
    const fx::test::RenderResult r = renderMotionBlur(chain.value(), s, mode);
    double worst = 0.0;
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 48; ++x)
        for (int c = 0; c < 4; ++c)
          worst = std::max(worst, std::abs(r.output.pixel(x, y)[c] - boxOfEdge(x, c, 6.0)));
    CHECK_MESSAGE(worst <= 1.0 / 10 + 1e-5, worst);
  });
}

TEST_CASE("motion_blur: odd sizes, 1x1 and camera-like rotation match the reference") {
  // A velocity field that turns around the centre (a camera roll) with depth noise: the neighbour
  // max, the pixel's own direction and the depth weights all differ from pixel to pixel.
  for (auto [w, h] : {std::pair{37, 23}, std::pair{9, 17}}) {
    BlurScene s{fx::test::noiseImage(w, h, 11, 0.0f, 3.0f), flatImage(w, h, 0.0f),
                fx::test::noiseImage(w, h, 12, 0.9f, 0.999f)};
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        // Not quite symmetric, so that no two lengths tie for a tile's longest (fp32 and double
        // might break a tie differently).
        s.velocity.pixel(x, y)[0] = 0.9f * float(y - h / 2) + 0.011f * float(x);
        s.velocity.pixel(x, y)[1] = 0.83f * float(x - w / 2) + 0.0037f * float(y);
      }
    MotionBlurParams p;
    p.maxBlur = 8;
    p.samples = 16;
    checkReference(s, p, std::to_string(w) + "x" + std::to_string(h),
                   [](PassMode, const fx::test::RenderResult&) {});
  }
  BlurScene one{flatImage(1, 1, 0.25f, 0.5f, 0.75f, 1.0f), flatImage(1, 1, 300.0f, -7.0f),
                flatImage(1, 1, 0.5f)};
  MotionBlurParams p;
  auto chain = fx::test::chainFromText(motionBlurChainJson(p));
  REQUIRE(chain.ok());
  fx::test::forEachMode([&](PassMode mode) {
    const fx::test::RenderResult r = renderMotionBlur(chain.value(), one, mode);
    for (int c = 0; c < 4; ++c) CHECK(r.output.pixel(0, 0)[c] == one.color.pixel(0, 0)[c]);
  });
}

TEST_CASE("motion_blur: NaN and Inf in colour, velocity and depth never spread") {
  const int w = 40, h = 24;
  BlurScene s{fx::test::noiseImage(w, h, 5, 0.0f, 1.0f), flatImage(w, h, 10.0f, 3.0f),
              fx::test::noiseImage(w, h, 6, 0.95f, 0.999f)};
  const float nan = std::nanf(""), inf = INFINITY;
  s.color.pixel(10, 10)[0] = nan;
  s.color.pixel(20, 12)[1] = inf;
  s.color.pixel(30, 5)[2] = -inf;
  s.color.pixel(5, 20)[0] = 1e6f;
  s.velocity.pixel(15, 15)[0] = nan;
  s.velocity.pixel(25, 8)[1] = inf;
  s.velocity.pixel(33, 18)[0] = -1e30f;
  s.depth.pixel(12, 3)[0] = nan;
  s.depth.pixel(18, 19)[0] = -inf;
  MotionBlurParams p;
  auto chain = fx::test::chainFromText(motionBlurChainJson(p, true));
  REQUIRE(chain.ok());
  fx::test::forEachMode([&](PassMode mode) {
    const fx::test::RenderResult r = renderMotionBlur(chain.value(), s, mode, 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 4; ++c) {
          const float in = s.color.pixel(x, y)[c], out = r.output.pixel(x, y)[c];
          if (std::isfinite(in)) {
            CHECK_MESSAGE(std::isfinite(out), x << ", " << y << " c" << c);
          } else {
            // A non-finite pixel passes through as it is, in every channel.
            CHECK(std::isnan(in) == std::isnan(out));
          }
        }
  });
}

TEST_CASE("motion_blur: the scene renders velocity and depth for it, and no normals") {
  fx::effect::ExpandOptions o;
  o.scenePass = true;
  auto chain = fx::test::chainFromText(motionBlurChainJson(MotionBlurParams{}), o);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  std::vector<std::string> written;
  for (const auto& pass : chain.value().graph.passes)
    if (pass.name == "scene") written = pass.writes;
  auto has = [&](const char* name) {
    return std::find(written.begin(), written.end(), name) != written.end();
  };
  CHECK(has(fx::graph::kSceneColor));
  CHECK(has(fx::graph::kSceneVelocity));
  CHECK(has(fx::graph::kSceneDepth));
  CHECK(!has(fx::graph::kSceneNormal));
}
