// depth_of_field on the GPU in compute and fragment modes against tests/reference/depth_of_field.h:
// the thin-lens CoC of fronto-parallel planes, identities (focus on the plane, CoC 0), the
// separation of near and far fields at a depth step (no halo of one layer over the other beyond
// the stated widths, and the analytic spread of a blurred foreground), the far field's disc,
// non-finite input, and 1x1 and odd sizes. Scene depth is an r32f import; the camera's matrices
// (tests/reference/camera.h) are set in the executor's FrameInputs, as a scene would set them.
#include "tests/reference/depth_of_field.h"

#include <cmath>
#include <functional>
#include <string>

#include "tests/effects/effect_harness.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/reference/blur_testing.h"
#include "tests/reference/camera.h"

namespace {

using fx::effect::PassMode;
using fx::ref::DofParams;

std::string depthOfFieldChainJson(const DofParams& p, const std::string& extra = "") {
  return fx::test::oneEffectChain(
      "depth_of_field", std::string("\"mode\": \"") + (p.manual ? "manual" : "physical") +
                            "\", \"focal_length\": " + fx::test::paramText(p.focalLength) +
                            ", \"f_number\": " + fx::test::paramText(p.fNumber) +
                            ", \"focus_distance\": " + fx::test::paramText(p.focusDistance) +
                            ", \"sensor_height\": " + fx::test::paramText(p.sensorHeight) +
                            ", \"near_start\": " + fx::test::paramText(p.nearStart) +
                            ", \"near_end\": " + fx::test::paramText(p.nearEnd) +
                            ", \"far_start\": " + fx::test::paramText(p.farStart) +
                            ", \"far_end\": " + fx::test::paramText(p.farEnd) +
                            ", \"max_radius\": " + fx::test::paramText(p.maxRadius) + extra);
}

fx::effect::ExpandedChain expandDepthOfField(const DofParams& p, const std::string& extra = "",
                                             bool fp32 = true) {
  auto chain =
      fx::test::chainFromText(depthOfFieldChainJson(p, extra),
                              fp32 ? fx::test::fp32Options() : fx::effect::ExpandOptions{});
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return chain.value();
}

// A colour image and its window depth (channel 0), in image order (top row first).
struct DofScene {
  fx::Image color, depth;
};

using fx::test::flatImage;

// Depth d(x) per column (window depth), the same in every row.
fx::Image depthColumns(int w, int h, const std::function<double(int)>& d) {
  fx::Image img = flatImage(w, h, 0, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.pixel(x, y)[0] = float(d(x));
  return img;
}

// Renders with scene.color and scene.depth as imports and the camera's clip planes of `p`.
fx::Image renderDepthOfField(const fx::effect::ExpandedChain& expanded, const DofScene& s,
                             PassMode mode, const DofParams& p) {
  // The camera a scene would set: a glTF perspective camera with the clip planes of `p` at the
  // origin, looking down -z; fx_linear_depth reads fx_proj and fx_far.
  fx::ref::CameraParams camera;
  camera.aspect = double(s.color.width) / s.color.height;
  camera.znear = p.nearPlane, camera.zfar = p.farPlane;
  fx::gl::FrameInputs in;
  in.nearPlane = float(p.nearPlane);
  in.farPlane = float(p.farPlane);
  auto set = [](const fx::ref::Mat4& m, float* out) {
    for (size_t k = 0; k < 16; ++k) out[k] = float(m[k]);
  };
  set(fx::ref::projectionMatrix(camera), in.proj);
  set(fx::ref::inverseProjectionMatrix(camera), in.invProj);
  set(fx::ref::projectionMatrix(camera), in.viewProj);
  set(fx::ref::inverseProjectionMatrix(camera), in.invViewProj);
  return fx::test::renderWithScene(expanded, s.color, {&s.depth}, mode, in).output;
}

template <class Check>
void renderEachMode(const fx::effect::ExpandedChain& chain, const DofScene& s, const DofParams& p,
                    Check&& check) {
  fx::test::forEachMode([&](PassMode mode) { check(renderDepthOfField(chain, s, mode, p)); });
}

// The manual ranges of the layer tests: full near blur (-16 px) at 1 m, sharp from 2 m to 8 m,
// full far blur (+16 px) from 20 m, so the depths below give exact CoCs of -16, 0 and +16.
DofParams layers() {
  DofParams p;
  p.manual = true;
  p.nearStart = 1.0, p.nearEnd = 2.0, p.farStart = 8.0, p.farEnd = 20.0;
  p.maxRadius = 16.0;
  return p;
}
constexpr double kNearZ = 1.0, kSharpZ = 5.0;  // and the far plane (window depth 1) for far

// A depth step at column `step`: the left columns at window depth dl, the rest at dr; colours
// red on the left, blue on the right.
DofScene stepScene(int w, int h, int step, double dl, double dr) {
  DofScene s;
  s.color = flatImage(w, h, 0, 0, 1, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < step; ++x) s.color.pixel(x, y)[2] = 0, s.color.pixel(x, y)[0] = 1;
  s.depth = depthColumns(w, h, [&](int x) { return x < step ? dl : dr; });
  return s;
}

}  // namespace

TEST_CASE("depth_of_field: the CoC of fronto-parallel planes is the thin lens's to 1%") {
  // Bands of 16 columns, each a plane at one view distance (the last at the far plane, window
  // depth 1, where the CoC is the far plane's, finite). view = coc writes the full-resolution
  // CoC (b - r, in pixels), so this is the CoC the composite blends with. fp32 linearisation of
  // window depth loses under 1e-4 relative at these distances (the cancellation in f - d (f - n)
  // is largest at the far plane, 1e-5 / 0.1), far inside 1%; 1e-3 px absolute covers the bands in
  // focus.
  const double zs[] = {0.6, 1.5, 3.0, 5.5, 9.0, 20.0, 50.0};
  for (int height : {48, 96}) {
    for (int variant = 0; variant < 3; ++variant) {
      DofParams p;
      p.focalLength = 85.0, p.fNumber = 1.8, p.focusDistance = 5.5, p.sensorHeight = 24.0;
      p.maxRadius = 32.0;
      if (variant == 1) p.fNumber = 0.7, p.sensorHeight = 8.0;  // many bands clamp at 32
      if (variant == 2) p = layers();
      DofScene s;
      s.color = fx::test::noiseImage(128, height, 3);
      auto depthOf = [&](int x) {
        const int band = x / 16;
        return band < 7 ? fx::ref::dofWindowDepth(p, zs[band]) : 1.0;
      };
      s.depth = depthColumns(128, height, depthOf);
      CAPTURE(height);
      CAPTURE(variant);
      renderEachMode(expandDepthOfField(p, ", \"view\": \"coc\""), s, p, [&](const fx::Image& out) {
        int bad = 0;
        for (int x = 0; x < 128; ++x) {
          const double z = fx::ref::dofViewDistance(p, depthOf(x));
          const double want = fx::ref::dofCoc(p, z, height);
          const double got = double(out.pixel(x, height / 2)[2]) - out.pixel(x, height / 2)[0];
          if (std::abs(got - want) > 0.01 * std::abs(want) + 1e-3 && ++bad <= 3)
            MESSAGE("x " << x << " z " << z << ": gpu " << got << ", thin lens " << want);
        }
        CHECK(bad == 0);
      });
    }
  }
}

TEST_CASE("depth_of_field: focus on the plane and CoC 0 everywhere are the identity") {
  // A plane at the focus distance: its window depth, stored in fp32 and linearised in fp32, is
  // off by under 1e-5 relative (see above), which moves the CoC by under 1e-3 px: far below the
  // 0.5 px where the composite starts to blend and the near field starts to count, so the input
  // passes through bit for bit (NaN and Inf included), with the native rgba16f intermediates.
  // CoC 0 everywhere (max_radius 0, or manual ranges that hold every depth in focus) likewise.
  const fx::Image color = fx::test::withHardValues(fx::test::noiseImage(64, 48, 5, -0.5f, 4.0f));
  DofParams focus;
  focus.fNumber = 0.7;
  DofParams zero = layers();
  zero.maxRadius = 0.0;
  DofParams allSharp = layers();
  allSharp.nearStart = allSharp.nearEnd = 0.0, allSharp.farStart = allSharp.farEnd = 1000.0;
  const DofParams cases[] = {focus, zero, allSharp};
  for (int k = 0; k < 3; ++k) {
    const DofParams& p = cases[k];
    DofScene s{color, {}};
    CAPTURE(k);
    if (k == 0)
      s.depth = depthColumns(64, 48, [&](int) { return fx::ref::dofWindowDepth(p, 5.5); });
    else  // every depth from the near plane to the far plane
      s.depth = depthColumns(64, 48, [](int x) { return x / 63.0; });
    renderEachMode(expandDepthOfField(p, "", false), s, p, [&](const fx::Image& out) {
      CHECK(fx::test::checkNear(out, fx::ref::toDouble(color), 0.0, 0.0, "identity") == 0);
    });
  }
}

TEST_CASE("depth_of_field: a sharp foreground gets no halo from the blurred background") {
  // Red in focus on the left, blue at the far plane (CoC +16 px) on the right. The sharp side
  // is the input exactly (halo width 0: the composite takes the input where the CoC is under
  // 0.5 px). On the blurred side the far field excludes the sharp pixels, whose discs reach no
  // farther than themselves, so red appears only where the bilinear upsampling of the half-
  // resolution far layer reaches across the step: the stated width is 1 full-resolution pixel
  // for a step on a 2x2 block boundary, 2 for one inside a block (then the block's colour mixes
  // red at weight 1e-3 / 16, far below the 1e-3 checked).
  const DofParams p = layers();
  for (int step : {48, 49}) {
    const DofScene s = stepScene(96, 32, step, fx::ref::dofWindowDepth(p, kSharpZ), 1.0);
    CAPTURE(step);
    renderEachMode(expandDepthOfField(p), s, p, [&](const fx::Image& out) {
      for (int x = 0; x < 96; ++x) {
        const float* o = out.pixel(x, 16);
        CAPTURE(x);
        if (x < step)
          CHECK((o[0] == 1.0f && o[2] == 0.0f));
        else if (x >= step + (step % 2 == 0 ? 1 : 2))
          CHECK((std::abs(o[0]) <= 1e-3 && std::abs(o[2] - 1.0) <= 1e-3));
      }
    });
  }
}

TEST_CASE("depth_of_field: a blurred foreground spreads over the sharp background") {
  // Red at CoC -16 px on the left, blue in focus on the right. Each red pixel scatters a disc of
  // radius 16, so a background pixel at distance s from the step is covered by the fraction of
  // its disc beyond the step (dofHalfPlaneCoverage): 1/2 at the step, 0 from s = 16. The gather
  // estimates that with 49 samples on 3 rings at half resolution: each sample stands for 1/49 of
  // the disc, and the coverage ramp and the bilinear upsampling smooth the count, so the coverage
  // is within 0.05 (measured: 0.018);
  // beyond s = 16 + 3 (the disc, the half-pixel coverage ramp, the bilinear reach) the background
  // is the input exactly, and deep inside the foreground (s < -19) it is red.
  // The step lies on a 2x2 block boundary, at 48 inside a 16-pixel tile of half resolution and
  // at 60 two half-resolution pixels before a tile's edge, so the spread crosses into the next
  // tile through the neighbourhood dilation.
  const DofParams p = layers();
  for (int step : {48, 60}) {
    CAPTURE(step);
    const DofScene s = stepScene(96, 32, step, fx::ref::dofWindowDepth(p, kNearZ),
                                 fx::ref::dofWindowDepth(p, kSharpZ));
    renderEachMode(expandDepthOfField(p), s, p, [&](const fx::Image& out) {
      double worst = 0.0;
      for (int x = 0; x < 96; ++x) {
        const float* o = out.pixel(x, 16);
        const double dist = x + 0.5 - step;  // > 0 on the background
        CAPTURE(x);
        CHECK(std::abs(o[0] + o[2] - 1.0) <= 1e-4);  // a blend of red and blue, nothing else
        if (dist > 0.0) {
          const double want = fx::ref::dofHalfPlaneCoverage(-dist, 16.0);
          worst = std::max(worst, std::abs(o[0] - want));
          CHECK(std::abs(o[0] - want) <= 0.05);
          if (dist > 19.0) CHECK((o[0] == 0.0f && o[2] == 1.0f));
        } else if (dist < -19.0) {
          CHECK(std::abs(o[0] - 1.0) <= 1e-4);
        }
      }
      if (std::getenv("FX_EFFECT_ERRORS")) MESSAGE("near spread: worst coverage error " << worst);
    });
  }
}

TEST_CASE("depth_of_field: the far field blurs a colour edge by a disc of the CoC's radius") {
  // A plane at the far plane (CoC +16 px) with a red | blue edge: the disc blur of the edge is
  // the half-plane coverage of a disc of radius 16 at the pixel's distance from it. Each of the
  // (2K + 1)^2 samples stands for an equal share of the disc, so the gather's step response is
  // within one sample's share smoothed by the coverage ramp and the bilinear upsampling: every
  // quality is within 0.05 of it (measured: low 0.036, medium 0.018, high 0.014). Red and blue
  // always sum to 1: the normalised weights make a blend of the two and nothing else.
  const DofParams p = layers();
  const DofScene s = stepScene(96, 32, 48, 1.0, 1.0);
  for (const std::string quality : {"low", "medium", "high"}) {
    CAPTURE(quality);
    renderEachMode(expandDepthOfField(p, ", \"quality\": \"" + quality + "\""), s, p,
                   [&](const fx::Image& out) {
                     double worst = 0.0;
                     for (int x = 0; x < 96; ++x) {
                       const float* o = out.pixel(x, 16);
                       const double want = fx::ref::dofHalfPlaneCoverage(48.0 - (x + 0.5), 16.0);
                       CAPTURE(x);
                       worst = std::max(worst, std::abs(o[0] - want));
                       CHECK(std::abs(o[0] - want) <= 0.05);
                       CHECK(std::abs(o[0] + o[2] - 1.0) <= 1e-4);
                     }
                     if (std::getenv("FX_EFFECT_ERRORS"))
                       MESSAGE(quality << " far disc: worst error " << worst);
                   });
  }
}

TEST_CASE("depth_of_field: no NaN at the far plane, from NaN depth or from NaN and Inf colour") {
  // Blurred everywhere (the far plane at +16 px, NaN and Inf depth counting as the far plane;
  // then all at -16 px in the near field): NaN, Inf, -Inf and 1e6 pixels count as 0 or are
  // clamped to the rgba16f range in the blurred layers, so nothing non-finite comes out.
  const fx::Image color = fx::test::withHardValues(fx::test::noiseImage(64, 48, 7, -0.5f, 4.0f));
  const DofParams p = layers();
  for (double z : {0.0, kNearZ}) {
    DofScene s{color, depthColumns(64, 48, [&](int) {
                 return z == 0.0 ? 1.0 : fx::ref::dofWindowDepth(p, z);
               })};
    if (z == 0.0) {
      s.depth.pixel(3, 3)[0] = std::nanf("");
      s.depth.pixel(20, 7)[0] = INFINITY;
    }
    CAPTURE(z);
    for (bool fp32 : {true, false})
      renderEachMode(expandDepthOfField(p, "", fp32), s, p,
                     [&](const fx::Image& out) { CHECK(fx::test::countNonFinite(out) == 0); });
  }
}

TEST_CASE("depth_of_field: 1x1 and odd sizes blur a uniform colour to itself") {
  // Random depths from the near plane to the far plane (CoCs from -16 to +16 px in the manual
  // ranges) under one colour: every layer is a normalised mean of that colour, so the output is
  // the colour to fp32 rounding (1e-5 relative for means of at most 121 samples, and the near
  // layer's premultiplied blend), with no NaN, whatever the size's halving and tiling does.
  const DofParams p = layers();
  for (const auto& item : {std::pair{1, 1}, {1, 3}, {3, 1}, {2, 2}, {37, 23}, {5, 64}, {130, 7}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    DofScene s{flatImage(w, h, 0.5f, 0.25f, 2.0f, 1.0f), fx::test::noiseImage(w, h, 11)};
    CAPTURE(w);
    CAPTURE(h);
    renderEachMode(expandDepthOfField(p), s, p, [&](const fx::Image& out) {
      CHECK(fx::test::countNonFinite(out) == 0);
      CHECK(fx::test::checkNear(out, fx::ref::toDouble(s.color), 0.0, 1e-5, "uniform") == 0);
    });
  }
}

TEST_CASE("depth_of_field: pixels beyond the declared footprint do not change the result") {
  // The footprint (100 px) bounds how far the effect reads: change colour and depth everywhere
  // farther than 100 columns from columns 120..135 of a 256-wide image and those columns come
  // out bit for bit the same. The changes are the worst for reach: foreground at the full near
  // CoC, which widens the tiles' gather radius.
  const DofParams p = layers();
  DofScene a{fx::test::noiseImage(256, 48, 21), fx::test::noiseImage(256, 48, 22, 0.9f, 1.0f)};
  DofScene b = a;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 256; ++x)
      if (x < 20 || x >= 236) {
        b.color.pixel(x, y)[0] = 50.0f;
        b.depth.pixel(x, y)[0] = float(fx::ref::dofWindowDepth(p, kNearZ));
      }
  const fx::effect::ExpandedChain chain = expandDepthOfField(p);
  fx::test::forEachMode([&](PassMode mode) {
    const fx::Image ra = renderDepthOfField(chain, a, mode, p),
                    rb = renderDepthOfField(chain, b, mode, p);
    int differ = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 120; x < 136; ++x)
        for (int c = 0; c < 4; ++c) differ += ra.pixel(x, y)[c] != rb.pixel(x, y)[c];
    CHECK(differ == 0);
    // And the change does reach inside the footprint (the test could fail).
    int inside = 0;
    for (int y = 0; y < 48; ++y) inside += ra.pixel(25, y)[0] != rb.pixel(25, y)[0];
    CHECK(inside > 0);
  });
}
