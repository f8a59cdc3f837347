// color_grade's lut_interp (trilinear, tetrahedral) and the baked grade look of
// tools/make-luts.py against tests/reference/color_grade.h: the tetrahedral lookup against
// sampleTetrahedral, exactness at lattice points and on an affine LUT, the hard inputs, the
// committed LUT files against the reference's own bake, and the error against the analytic look
// falling with the LUT size 17, 33, 65. Both execution modes.
#include <limits>

#include "tests/effects/color_test_util.h"
#include "tests/reference/color_grade.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ColorGradeParams;
using fx::ref::Rgb;
using fx::test::RenderResult;

// The look the LUT files bake (tools/make-luts.py's LOOK; keep the two in step).
ColorGradeParams gradeLook() {
  ColorGradeParams p;
  p.lutStrength = 0.0;
  p.contrast = 1.25;
  p.brightness = 0.2;
  p.saturation = 1.3;
  p.hueShift = 10.0;
  p.balance = {1.06, 1.0, 0.92};
  return p;
}

// lut(e) = oetf(grade(eotf(e))), the bake of tools/make-luts.py, in double.
std::array<double, 3> bakedLook(double r, double g, double b) {
  // The steps of fx::ref::colorGrade, on doubles (colorGrade itself reads floats).
  const ColorGradeParams look = gradeLook();
  Rgb c = fx::ref::srgbDecode({r, g, b});
  for (size_t i = 0; i < 3; ++i) c[i] *= look.balance[i] * std::exp2(look.brightness);
  for (double& v : c) {
    const double m = std::abs(v) / 0.18;
    v = m > 0.0 ? (v < 0 ? -1.0 : 1.0) * 0.18 * std::pow(m, look.contrast) : 0.0;
  }
  const double y = fx::ref::luminance(c);
  for (double& v : c) v = y + (v - y) * look.saturation;
  c = fx::ref::hueRotate(c, look.hueShift);
  const Rgb e = fx::ref::srgbEncode(c);
  return {e[0], e[1], e[2]};
}

std::string interpName(bool tetrahedral) { return tetrahedral ? "tetrahedral" : "trilinear"; }

fx::effect::ExpandedChain lutChain(const std::string& lutPath, bool srgb, bool tetrahedral,
                                   const std::string& extra = "") {
  fx::effect::ExpandOptions options;
  options.fp32 = true;
  auto chain = fx::test::chainFromText(
      R"({"effects": [{"effect": "color_grade", "params": {"lut": ")" + lutPath +
          R"(", "lut_space": ")" + (srgb ? "srgb" : "linear") + R"(", "lut_interp": ")" +
          interpName(tetrahedral) + "\"" + extra + R"(}}], "output_format": "rgba32f"})",
      options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

ColorGradeParams lutOnly(const fx::effect::CubeLut* lut, bool srgb, bool tetrahedral) {
  ColorGradeParams p;
  p.lut = lut;
  p.lutSrgb = srgb;
  p.tetrahedral = tetrahedral;
  return p;
}

const float kDmin[3] = {-0.25f, -0.25f, -0.25f}, kDmax[3] = {1.75f, 1.75f, 1.75f};

// A curved 9^3 LUT over [-0.25, 1.75]: lattice spacing 0.25, so every lattice value, its
// coordinate (e + 0.25) / 2 * 8 and hence the lattice point itself are exact in fp32.
std::string curvedLut() {
  return fx::test::writeCube("curved9", 9, kDmin, kDmax, [](double r, double g, double b) {
    return std::array<double, 3>{r * r - 0.3 * g, 0.5 + 0.5 * std::sin(4.0 * g + b),
                                 b * b * b + 0.2 * r * g};
  });
}

}  // namespace

TEST_CASE("color_grade: tetrahedral lookups match sampleTetrahedral in fp32") {
  // Four exact texel fetches and fp32 weights: the only error is fp32 arithmetic on the
  // coordinate and the weighted sum, ~1e-7 relative; 1e-5 relative to max(|ref|, 0.1) is the
  // same tolerance as the grade's other fp32 checks. Inputs beyond the domain on both sides.
  const std::string path = curvedLut();
  const fx::effect::CubeLut lut = fx::test::loadLut(path);
  const ColorGradeParams p = lutOnly(&lut, false, true);
  const auto chain = lutChain(path, false, true);
  const fx::Image input = fx::test::noiseImage(97, 41, 5, -0.6f, 2.2f);
  fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
    const auto w = fx::test::relativeError(
        r.output,
        [&](int x, int y, int c) { return fx::ref::colorGrade(p, r.input.pixel(x, y))[size_t(c)]; },
        0.1, 3);
    MESSAGE("tetrahedral " << fx::test::modeName(mode) << ": " << w.str());
    CHECK_MESSAGE(w.err <= 1e-5, w.str());
  });
}

TEST_CASE("color_grade: tetrahedral is exact at lattice points") {
  // Every lattice point of a curved LUT (corners 0 and N-1 included, where the cell is the last
  // one and a fraction is exactly 1): the weights are exactly 0 and 1, so the lookup returns the
  // file's value itself. The grade then mixes it in at strength 1, mix(c, lut, 1), which GPUs
  // may evaluate as c + (lut - c): exact too when both are multiples of 2^-10 below 4 in
  // magnitude, as the inputs (multiples of 0.25) and this LUT's values (the curved LUT rounded
  // to 2^-10) are. So the output must equal the file's value bit for bit.
  const std::string path =
      fx::test::writeCube("curved9q", 9, kDmin, kDmax, [](double r, double g, double b) {
        std::array<double, 3> v = {r * r - 0.3 * g, 0.5 + 0.5 * std::sin(4.0 * g + b),
                                   b * b * b + 0.2 * r * g};
        for (double& x : v) x = std::round(x * 1024.0) / 1024.0;
        return v;
      });
  const fx::effect::CubeLut lut = fx::test::loadLut(path);
  const int n = lut.size;
  fx::Image input = fx::test::blankImage(n * n, n);
  for (int b = 0; b < n; ++b)
    for (int g = 0; g < n; ++g)
      for (int rr = 0; rr < n; ++rr) {
        float* px = input.pixel(g * n + rr, b);
        const int idx[3] = {rr, g, b};
        for (int c = 0; c < 3; ++c) px[c] = kDmin[c] + 0.25f * float(idx[c]);
        px[3] = 1.0f;
      }
  const auto chain = lutChain(path, false, true);
  fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
    int wrong = 0;
    for (int b = 0; b < n; ++b)
      for (int g = 0; g < n; ++g)
        for (int rr = 0; rr < n; ++rr)
          for (int c = 0; c < 3; ++c) {
            const float out = r.output.pixel(g * n + rr, b)[c], want = lut.at(rr, g, b)[c];
            if (out != want && wrong < 5)
              MESSAGE("lattice point " << rr << " " << g << " " << b << " channel " << c << ": "
                                       << out << " instead of " << want);
            wrong += out != want;
          }
    CHECK_MESSAGE(wrong == 0, fx::test::modeName(mode) << ": " << wrong << " channels off");
  });
}

TEST_CASE("color_grade: trilinear and tetrahedral are both exact on an affine LUT") {
  // Both interpolations reproduce an affine map exactly (each is a weighted mean of the corners
  // with weights that reproduce the position), so inside the domain the output is the map
  // itself up to fp32: 1e-5 relative to max(|ref|, 0.1) for tetrahedral; trilinear adds the
  // GPU filter's weight quantisation on hardware (q = 2^-7 per axis times the lattice step,
  // see test_color_grade.cpp), and llvmpipe filters float textures with fp32 weights.
  const double m[3][3] = {{0.9, 0.2, -0.1}, {-0.3, 1.1, 0.25}, {0.05, -0.15, 0.8}};
  const double off[3] = {0.02, -0.05, 0.1};
  auto affine = [&](double r, double g, double b) {
    std::array<double, 3> v;
    for (int i = 0; i < 3; ++i) v[size_t(i)] = m[i][0] * r + m[i][1] * g + m[i][2] * b + off[i];
    return v;
  };
  const std::string path = fx::test::writeCube("affine9", 9, kDmin, kDmax, affine);
  const fx::Image input = fx::test::noiseImage(61, 37, 17, -0.25f, 1.75f);
  for (bool tetrahedral : {false, true}) {
    CAPTURE(interpName(tetrahedral));
    // Lattice step 0.25 times the largest row sum of |m|, per axis, for the filter term.
    const double filter = tetrahedral || fx::test::isLlvmpipe() ? 0.0 : 3 * 0.25 * 1.4 / 128.0;
    const auto chain = lutChain(path, false, tetrahedral);
    fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
      const auto w =
          fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
            const float* px = r.input.pixel(x, y);
            *ref = affine(px[0], px[1], px[2])[size_t(c)];
            return std::abs(g - *ref) / (1e-5 * std::max(std::abs(*ref), 0.1) + filter);
          });
      MESSAGE("affine " << interpName(tetrahedral) << " " << fx::test::modeName(mode) << ": "
                        << w.str());
      CHECK_MESSAGE(w.err <= 1.0, w.str());
    });
  }
}

TEST_CASE("color_grade: tetrahedral keeps the hard-input behaviour") {
  // As test_color_grade.cpp's hard-input case, with lut_interp tetrahedral: finite within
  // 65504, NaN and +-Inf are 0 (identical to the 0 grey), and the reference within fp32 relative
  // to the pixel's scale (no filter term: the fetches are exact).
  const fx::Image input = fx::test::gradeHardInputs();
  const std::string path = fx::test::repoPath("assets/luts/warm_33.cube");
  const fx::effect::CubeLut lut = fx::test::loadLut(path);
  ColorGradeParams p{&lut, true, 1.0, float(2.2), 1.0, 2.0, 30.0, {float(1.2), 1, float(0.7)}};
  p.tetrahedral = true;
  const auto chain =
      lutChain(path, true, true,
               R"(, "contrast": 2.2, "brightness": 1, "saturation": 2, "hue_shift": 30,)"
               R"( "balance": [1.2, 1, 0.7])");
  fx::test::renderEachMode(chain, input, [&](PassMode, const RenderResult& r) {
    fx::test::checkFiniteWithinHalf(r.output);
    const auto w = fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
      double scale = 0;
      *ref = fx::ref::colorGrade(p, r.input.pixel(x, y), &scale)[size_t(c)];
      return std::abs(g - *ref) / (1e-5 * std::max({std::abs(*ref), scale, 0.1}));
    });
    CHECK_MESSAGE(w.err <= 1.0, w.str());
    for (int x : {0, 1, 2})
      for (int c = 0; c < 3; ++c) CHECK(r.output.pixel(x, 0)[c] == r.output.pixel(8, 0)[c]);
  });
}

TEST_CASE("color_grade: the committed grade-look LUTs are the reference's bake") {
  // tools/make-luts.py and this file's bakedLook() compute the same look in double; the files
  // hold 7 decimals (within 5e-8 of the bake) read into floats (half an ulp: 2^-24 |v|; the
  // look's saturated corners reach |v| = 8 in encoded units).
  for (int size : {17, 33}) {
    CAPTURE(size);
    const fx::effect::CubeLut lut = fx::test::loadLut(
        fx::test::repoPath("assets/luts/grade_look_" + std::to_string(size) + ".cube"));
    REQUIRE(lut.size == size);
    double worst = 0;
    for (int b = 0; b < size; ++b)
      for (int g = 0; g < size; ++g)
        for (int r = 0; r < size; ++r) {
          const double d = size - 1.0;
          const auto v = bakedLook(r / d, g / d, b / d);
          for (int c = 0; c < 3; ++c) {
            const double tol = 5e-8 + std::ldexp(std::max(1.0, std::abs(v[size_t(c)])), -24);
            worst = std::max(worst, std::abs(double(lut.at(r, g, b)[c]) - v[size_t(c)]) / tol);
          }
        }
    CHECK_MESSAGE(worst <= 1.0, "largest difference " << worst << " of the tolerance");
  }
}

TEST_CASE("color_grade: the LUT's error against the analytic look falls with its size") {
  // The LUT path (neutral controls, the grade-look LUT, sRGB space) against the analytic look
  // (the LUT off, the look's controls on) in double, for inputs in [0, 1]. Piecewise-linear
  // interpolation of a C^2 function errs by at most h^2/8 times its second derivative (h =
  // 1/(N-1)), so halving h (17 -> 33 -> 65) divides the error by 4 where the look is smooth.
  // It is not smooth everywhere: contrast's power c^1.25 has an unbounded second derivative at
  // black, where the error falls only as h^1.25 (a factor 2.38), and the sRGB pieces meet with
  // a kink (negatives, which saturation 1.3 makes, cross the OETF's linear segment): at a kink
  // the error is first order, at most h/4 times the jump in slope, and falls by 2. So the RMSE,
  // dominated by the smooth interior, must fall by at least 3 per halving; an interpolation that
  // is only first-order accurate everywhere (a lookup off by a fraction of a texel) falls by 2
  // and fails it. The maximum, over 4096 random pixels near the kinks, must fall by at least
  // 1.5 (2 in the limit, less when the sample misses the worst point of the finer lattice). 65 is
  // baked here from the reference (8 MB of text is not committed; tools/make-luts.py --size 65
  // writes the same).
  const std::string p17 = fx::test::repoPath("assets/luts/grade_look_17.cube");
  const std::string p33 = fx::test::repoPath("assets/luts/grade_look_33.cube");
  const float unitMin[3] = {0, 0, 0}, unitMax[3] = {1, 1, 1};
  const std::string p65 = fx::test::writeCube("grade_look_65", 65, unitMin, unitMax, bakedLook);
  const fx::Image input = fx::test::noiseImage(64, 64, 23, 0.0f, 1.0f);
  const ColorGradeParams look = gradeLook();
  for (bool tetrahedral : {false, true}) {
    CAPTURE(interpName(tetrahedral));
    fx::test::forEachMode([&](PassMode mode) {
      double maxErr[3] = {0, 0, 0}, rmse[3] = {0, 0, 0};
      int k = 0;
      for (const std::string& path : {p17, p33, p65}) {
        auto r = fx::test::renderChain(lutChain(path, true, tetrahedral), input, mode);
        REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
        double sum = 0;
        for (int y = 0; y < input.height; ++y)
          for (int x = 0; x < input.width; ++x) {
            const Rgb ref = fx::ref::colorGrade(look, r->input.pixel(x, y));
            for (int c = 0; c < 3; ++c) {
              const double d = r->output.pixel(x, y)[c] - ref[size_t(c)];
              maxErr[k] = std::max(maxErr[k], std::abs(d));
              sum += d * d;
            }
          }
        rmse[k++] = std::sqrt(sum / (3.0 * input.width * input.height));
      }
      MESSAGE(interpName(tetrahedral)
              << " " << fx::test::modeName(mode) << ": max " << maxErr[0] << " " << maxErr[1] << " "
              << maxErr[2] << ", rmse " << rmse[0] << " " << rmse[1] << " " << rmse[2]);
      for (int i = 0; i < 2; ++i) {
        CHECK(rmse[i + 1] * 3.0 <= rmse[i]);
        CHECK(maxErr[i + 1] * 1.5 <= maxErr[i]);
      }
    });
  }
}
