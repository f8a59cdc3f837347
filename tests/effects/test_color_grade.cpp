// color_grade against tests/reference/color_grade.h: the adjustments in fp32, the LUT against
// cube_lut.h's sampleCube (warm_33 and a nonlinear LUT with a non-unit domain), the sRGB LUT
// space, the default identity, hard inputs and odd sizes, in compute and fragment modes.
#include <limits>

#include "tests/effects/color_test_util.h"
#include "tests/reference/color_grade.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ColorGradeParams;
using fx::test::RenderResult;

// The chain for `p` with `lutPath`; the reference gets the float-rounded values the GPU sees.
fx::effect::ExpandedChain gradeChain(const ColorGradeParams& p, const std::string& lutPath,
                                     const std::string& format = "rgba32f") {
  std::string params =
      "\"lut\": \"" + lutPath + "\", \"lut_space\": \"" + (p.lutSrgb ? "srgb" : "linear") +
      "\", \"lut_strength\": " + fx::test::jsonNumber(p.lutStrength) +
      ", \"contrast\": " + fx::test::jsonNumber(p.contrast) +
      ", \"brightness\": " + fx::test::jsonNumber(p.brightness) +
      ", \"saturation\": " + fx::test::jsonNumber(p.saturation) +
      ", \"hue_shift\": " + fx::test::jsonNumber(p.hueShift) + ", \"balance\": [" +
      fx::test::jsonNumber(p.balance[0]) + ", " + fx::test::jsonNumber(p.balance[1]) + ", " +
      fx::test::jsonNumber(p.balance[2]) + "]";
  fx::effect::ExpandOptions options;
  options.fp32 = true;
  auto chain = fx::test::chainFromText(R"({"effects": [{"effect": "color_grade", "params": {)" +
                                           params + R"(}}], "output_format": ")" + format + "\"}",
                                       options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

ColorGradeParams colorGradeFloatParams(ColorGradeParams p) {
  for (double* v : {&p.lutStrength, &p.contrast, &p.brightness, &p.saturation, &p.hueShift})
    *v = float(*v);
  for (double& v : p.balance) v = float(v);
  return p;
}

// Bound on |GPU - sampleCube| from the filter's fixed-point arithmetic. A trilinear result is
// affine in each axis' weight, so an error q in that weight moves the result by at most q times
// the largest step of the channel between lattice neighbours along that axis; summed over the
// three axes. 8 fractional weight bits alone give q <= 2^-8 (truncated), but the H100 (driver
// 580) measured up to 1.45x that bound, as if the texel coordinate were quantised to 1/256 before
// the weight is (two errors below 2^-8 each): q = 2^-7. llvmpipe filters float textures with fp32
// weights (measured ~1e-7); the tests check it against fp32 tolerances separately.
std::array<double, 3> lutFilterBound(const fx::effect::CubeLut& lut) {
  std::array<double, 3> bound = {0, 0, 0};
  const int n = lut.size;
  for (int axis = 0; axis < 3; ++axis) {
    double step[3] = {0, 0, 0};
    for (int b = 0; b < n; ++b)
      for (int g = 0; g < n; ++g)
        for (int r = 0; r + 1 < n; ++r) {
          int p0[3] = {r, g, b}, p1[3] = {r, g, b};
          std::swap(p0[0], p0[axis]);  // walk along `axis`
          std::swap(p1[0], p1[axis]);
          p1[axis] += 1;
          const float* v0 = lut.at(p0[0], p0[1], p0[2]);
          const float* v1 = lut.at(p1[0], p1[1], p1[2]);
          for (int c = 0; c < 3; ++c) step[c] = std::max(step[c], double(std::abs(v1[c] - v0[c])));
        }
    for (int c = 0; c < 3; ++c) bound[size_t(c)] += std::ldexp(step[c], -7);
  }
  return bound;
}

fx::Image gradeInput(int w, int h, uint32_t seed, float lo, float hi) {
  return fx::test::noiseImage(w, h, seed, lo, hi);
}

}  // namespace

TEST_CASE("color_grade: balance, brightness, contrast, saturation and hue match in fp32") {
  // LUT skipped (strength 0): pure fp32 arithmetic plus GLSL pow/cos/sin/exp2. Saturation and
  // the hue rotation mix channels, so each output channel carries the rounding of the pixel's
  // largest channel: relative to max(|ref|, scale, 0.1), scale being the largest |channel| before
  // the LUT (contrast 2.2 lifts an input of 4 to ~165).
  const double kTol = 1e-5;
  const std::string lut = fx::test::repoPath("assets/luts/identity_17.cube");
  const ColorGradeParams sets[] = {
      {nullptr, true, 0.0, 1.3, 0.5, 1.4, 37.0, {1.1, 0.95, 0.8}},
      {nullptr, true, 0.0, 0.6, -1.25, 0.0, 0.0, {1.0, 1.0, 1.0}},   // grey: luminance
      {nullptr, true, 0.0, 1.0, 0.0, 2.5, -150.0, {0.5, 2.0, 1.0}},  // contrast 1 is skipped
      {nullptr, true, 0.0, 2.2, 0.0, 1.0, 120.0, {1.0, 1.0, 1.0}},
  };
  const fx::Image input = gradeInput(61, 37, 3, -0.5f, 4.0f);
  for (const ColorGradeParams& set : sets) {
    const ColorGradeParams p = colorGradeFloatParams(set);
    const auto chain = gradeChain(p, lut);
    CAPTURE(p.contrast);
    CAPTURE(p.hueShift);
    fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
      const auto w =
          fx::test::worstOf(r.output, 4, [&](int x, int y, int c, double g, double* ref) {
            const float* px = r.input.pixel(x, y);
            double scale = 0;
            *ref = c == 3 ? double(px[3]) : fx::ref::colorGrade(p, px, &scale)[size_t(c)];
            return std::abs(g - *ref) / std::max({std::abs(*ref), scale, 0.1});
          });
      MESSAGE("adjustments " << fx::test::modeName(mode) << ": " << w.str());
      CHECK_MESSAGE(w.err <= kTol, w.str());
    });
  }
}

TEST_CASE("color_grade: hue_shift 120 turns red into green, saturation 0 gives luminance") {
  fx::Image input = fx::test::blankImage(2, 1);
  const float red[4] = {1, 0, 0, 1}, colour[4] = {0.9f, 0.2f, 0.4f, 1};
  std::copy(red, red + 4, input.pixel(0, 0));
  std::copy(colour, colour + 4, input.pixel(1, 0));
  const std::string lut = fx::test::repoPath("assets/luts/identity_17.cube");
  auto hue =
      fx::test::renderChain(gradeChain({nullptr, true, 0.0, 1.0, 0.0, 1.0, 120.0, {1, 1, 1}}, lut),
                            input, PassMode::compute);
  REQUIRE(hue.ok());
  CHECK(std::abs(hue->output.pixel(0, 0)[0]) < 1e-6);
  CHECK(std::abs(hue->output.pixel(0, 0)[1] - 1.0) < 1e-6);
  CHECK(std::abs(hue->output.pixel(0, 0)[2]) < 1e-6);
  auto grey =
      fx::test::renderChain(gradeChain({nullptr, true, 0.0, 1.0, 0.0, 0.0, 0.0, {1, 1, 1}}, lut),
                            input, PassMode::fragment);
  REQUIRE(grey.ok());
  const double y = 0.2126 * 0.9 + 0.7152 * double(0.2f) + 0.0722 * double(0.4f);
  for (int c = 0; c < 3; ++c) CHECK(std::abs(grey->output.pixel(1, 0)[c] - y) < 1e-6);
}

TEST_CASE("color_grade: LUT lookups match cube_lut.h's sampleCube within the filter bound") {
  // lut_space linear, strength 1, everything else neutral: the output is the LUT lookup with
  // the domain rule (clamped lookup plus the excess). Tolerance per channel: lutFilterBound()
  // (q = 2^-7 per axis, derived above) plus 1e-6 relative for the fp32 arithmetic.
  const float dmin[3] = {-0.25f, 0.0f, -0.5f}, dmax[3] = {1.5f, 2.0f, 1.25f};
  const std::string nonlinear =
      fx::test::writeCube("nonlinear9", 9, dmin, dmax, [](double r, double g, double b) {
        return std::array<double, 3>{r * r - 0.3 * g, 0.5 + 0.5 * std::sin(4.0 * g + b),
                                     b * b * b + 0.2 * r * g};
      });
  struct Case {
    std::string path;
    float lo, hi;  // input range: beyond the domain on both sides
  };
  for (const Case& k : {Case{fx::test::repoPath("assets/luts/warm_33.cube"), -0.2f, 1.3f},
                        Case{nonlinear, -0.6f, 2.4f}}) {
    const fx::effect::CubeLut lut = fx::test::loadLut(k.path);
    const std::array<double, 3> bound = lutFilterBound(lut);
    ColorGradeParams p{&lut, false, 1.0, 1.0, 0.0, 1.0, 0.0, {1, 1, 1}};
    const auto chain = gradeChain(p, k.path);
    const fx::Image input = gradeInput(97, 41, 5, k.lo, k.hi);
    CAPTURE(k.path);
    fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
      // In units of the bound: <= 1 passes.
      const auto w =
          fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
            *ref = fx::ref::colorGrade(p, r.input.pixel(x, y))[size_t(c)];
            return std::abs(g - *ref) / (bound[size_t(c)] + 1e-6 * std::max(1.0, std::abs(*ref)));
          });
      const auto abs =
          fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
            *ref = fx::ref::colorGrade(p, r.input.pixel(x, y))[size_t(c)];
            return std::abs(g - *ref);
          });
      MESSAGE("LUT " << k.path << " " << fx::test::modeName(mode) << ": bound " << bound[0] << " "
                     << bound[1] << " " << bound[2] << "; max |error| " << abs.str());
      CHECK_MESSAGE(w.err <= 1.0, w.str());
      // llvmpipe filters float textures with fp32 weights (measured: ~1e-7 on warm_33), so
      // there the lookup must also meet the fp32 tolerance of 1e-5 relative to max(|ref|, 0.1).
      if (fx::test::isLlvmpipe()) {
        const auto tight = fx::test::relativeError(
            r.output,
            [&](int x, int y, int c) {
              return fx::ref::colorGrade(p, r.input.pixel(x, y))[size_t(c)];
            },
            0.1, 3);
        CHECK_MESSAGE(tight.err <= 1e-5, tight.str());
      }
    });
  }
}

TEST_CASE("color_grade: the sRGB LUT space with partial strength and adjustments") {
  // The default use: warm_33 maps sRGB-encoded values, strength 0.6, and adjustments before it.
  // Tolerance: the filter bound carried through the sRGB EOTF (its slope at the looked-up
  // value, times the strength) plus 1e-5 relative to max(|ref|, 0.1) for fp32 and pow.
  const std::string path = fx::test::repoPath("assets/luts/warm_33.cube");
  const fx::effect::CubeLut lut = fx::test::loadLut(path);
  const std::array<double, 3> bound = lutFilterBound(lut);
  const ColorGradeParams p =
      colorGradeFloatParams({&lut, true, 0.6, 1.2, 0.25, 1.3, 20.0, {1.05, 1, 0.9}});
  const auto chain = gradeChain(p, path);
  const fx::Image input = gradeInput(64, 64, 9, -0.2f, 3.0f);
  auto eotfSlope = [](double v) {
    return v <= 0.04045 ? 1.0 / 12.92 : 2.4 / 1.055 * std::pow((v + 0.055) / 1.055, 1.4);
  };
  fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
    const auto w = fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
      const float* px = r.input.pixel(x, y);
      *ref = fx::ref::colorGrade(p, px)[size_t(c)];
      // The encoded LUT output this channel came from, for the EOTF slope.
      ColorGradeParams noLut = p;
      noLut.lutStrength = 0;
      const fx::ref::Rgb pre = fx::ref::colorGrade(noLut, px);
      const fx::ref::Rgb enc = fx::ref::lutLookup(lut, fx::ref::srgbEncode(pre));
      const double slope = eotfSlope(enc[size_t(c)] + bound[size_t(c)]);
      const double tol =
          p.lutStrength * slope * bound[size_t(c)] + 1e-5 * std::max(std::abs(*ref), 0.1);
      return std::abs(g - *ref) / tol;
    });
    MESSAGE("sRGB LUT space " << fx::test::modeName(mode) << ": " << w.str()
                              << " (in units of the tolerance)");
    CHECK_MESSAGE(w.err <= 1.0, w.str());
  });
}

TEST_CASE("color_grade: the defaults are an identity, for HDR values and negatives too") {
  // identity_17 in the sRGB space: the lattice is linear, so the lookup is exact up to the
  // filter's weights (bound 2^-7 / 16 per channel in encoded units) and the OETF/EOTF round
  // trip; values outside [0, 1] pass through the domain rule's excess.
  auto chain = fx::test::chainFromText(
      R"({"effects": [{"effect": "color_grade"}], "output_format": "rgba32f"})", [] {
        fx::effect::ExpandOptions o;
        o.fp32 = true;
        return o;
      }());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  const fx::Image input = gradeInput(50, 30, 12, -2.0f, 60.0f);
  fx::test::renderEachMode(chain.value(), input, [&](PassMode mode, const RenderResult& r) {
    const auto w = fx::test::worstOf(r.output, 4, [&](int x, int y, int c, double g, double* ref) {
      *ref = r.input.pixel(x, y)[c];
      // Filter bound 2^-11 in encoded units times the EOTF's largest slope inside the domain
      // (2.4 / 1.055 at 1), plus 1e-5 relative to max(|ref|, 0.1) for the pow round trip.
      return std::abs(g - *ref) /
             (2.4 / 1.055 * std::ldexp(1.0, -11) + 1e-5 * std::max(std::abs(*ref), 0.1));
    });
    MESSAGE("identity " << fx::test::modeName(mode) << ": " << w.str());
    CHECK_MESSAGE(w.err <= 1.0, w.str());
  });
}

TEST_CASE("color_grade: NaN, Inf, 1e6 and fp16 overflow give finite values within 65504") {
  const fx::Image input = fx::test::gradeHardInputs();
  const std::string path = fx::test::repoPath("assets/luts/warm_33.cube");
  const fx::effect::CubeLut lut = fx::test::loadLut(path);
  const std::array<double, 3> bound = lutFilterBound(lut);
  const ColorGradeParams p =
      colorGradeFloatParams({&lut, true, 1.0, 2.2, 1.0, 2.0, 30.0, {1.2, 1, 0.7}});
  const auto chain = gradeChain(p, path);
  fx::test::renderEachMode(chain, input, [&](PassMode, const RenderResult& r) {
    fx::test::checkFiniteWithinHalf(r.output);
    // Against the reference: fp32 relative to the pixel's scale, plus the LUT filter bound
    // through the EOTF's largest slope inside the domain (2.4 / 1.055).
    const auto w = fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
      double scale = 0;
      *ref = fx::ref::colorGrade(p, r.input.pixel(x, y), &scale)[size_t(c)];
      return std::abs(g - *ref) /
             (1e-5 * std::max({std::abs(*ref), scale, 0.1}) + 2.4 / 1.055 * bound[size_t(c)]);
    });
    CHECK_MESSAGE(w.err <= 1.0, w.str());
    // NaN and +-Inf count as 0: the NaN, Inf and -Inf greys match the 0 grey exactly.
    for (int x : {0, 1, 2})
      for (int c = 0; c < 3; ++c) CHECK(r.output.pixel(x, 0)[c] == r.output.pixel(8, 0)[c]);
  });
}

TEST_CASE("color_grade: 1x1 and odd sizes") {
  const std::string path = fx::test::repoPath("assets/luts/warm_33.cube");
  const fx::effect::CubeLut lut = fx::test::loadLut(path);
  const ColorGradeParams p =
      colorGradeFloatParams({&lut, false, 0.8, 1.1, 0.0, 1.2, -20.0, {1, 1, 1}});
  const auto chain = gradeChain(p, path);
  const std::array<double, 3> bound = lutFilterBound(lut);
  for (const auto& item : {std::pair{1, 1}, std::pair{37, 19}, std::pair{255, 3}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    const fx::Image input = gradeInput(w, h, 21, 0.0f, 1.2f);
    CAPTURE(w);
    CAPTURE(h);
    fx::test::renderEachMode(chain, input, [&](PassMode, const RenderResult& r) {
      const auto e =
          fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
            double scale = 0;
            *ref = fx::ref::colorGrade(p, r.input.pixel(x, y), &scale)[size_t(c)];
            return std::abs(g - *ref) / (1e-5 * std::max({std::abs(*ref), scale, 0.1}) +
                                         p.lutStrength * bound[size_t(c)]);
          });
      CHECK_MESSAGE(e.err <= 1.0, e.str());
    });
  }
}
