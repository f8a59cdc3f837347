// gaussian_blur's quality settings (taps exact/linear, truncation 3sigma/4sigma, resolution
// full/half) against tests/reference/blur.h, on the GPU in compute (tiled and untiled) and
// fragment modes.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "engine/effect/effect_file.h"
#include "tests/effects/color_test_util.h"
#include "tests/effects/effect_harness.h"
#include "tests/expanded_lookup.h"
#include "tests/reference/blur.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::GaussianQuality;
using fx::ref::ImageD;
using fx::test::Diff;
using fx::test::RenderResult;

struct Setting {
  const char* taps;
  const char* truncation;
  const char* resolution = "full";
  [[nodiscard]] GaussianQuality quality() const {
    GaussianQuality q;
    q.linear = std::string(taps) == "linear";
    q.fourSigma = std::string(truncation) == "4sigma";
    q.half = std::string(resolution) == "half";
    return q;
  }
  [[nodiscard]] std::string name() const {
    return std::string(taps) + "/" + truncation + "/" + resolution;
  }
};

const Setting kSettings[] = {{"exact", "3sigma"},         {"linear", "3sigma"},
                             {"exact", "4sigma"},         {"linear", "4sigma"},
                             {"exact", "3sigma", "half"}, {"linear", "3sigma", "half"},
                             {"exact", "4sigma", "half"}, {"linear", "4sigma", "half"}};

std::string gaussianQualityChainJson(double sigma, const Setting& s) {
  return fx::test::oneEffectChain(
      "gaussian_blur", "\"sigma\": " + fx::test::jsonNumber(sigma) + ", \"taps\": \"" + s.taps +
                           "\", \"truncation\": \"" + s.truncation + "\", \"resolution\": \"" +
                           s.resolution + "\"");
}

fx::effect::ExpandOptions options(bool tile) {
  fx::effect::ExpandOptions o = fx::test::fp32Options();
  o.tile = tile;
  return o;
}

// How far a bilinear fetch's fraction may be off. llvmpipe filters with fp32 weights: the
// texel coordinate x (at most the side plus the radius, 63) goes to uv = x * (1 / side) and back
// in fp32, about 4 roundings of 2^-24 x. Hardware keeps 8 fractional bits (NVIDIA, the Direct3D
// minimum): 2^-8 if it truncates.
double gaussianQualityFilterStep(int side) {
  return fx::test::isLlvmpipe() ? 4.0 * std::ldexp(1.0, -24) * (side + 64) : std::ldexp(1.0, -8);
}

// What linear taps add to the exact sum's error when each fetch's fraction is off by at most e:
// a pair of weight w between texels a and b moves by at most e w |a - b| <= e w D, D the spread
// (max - min) of the pass's input, so a pass moves by at most e D (the pair weights sum to at
// most 1). The v pass's input spreads no more than the image, and it passes the h error through
// undamped: 2 e D in all.
double linearBound(double e, double spread) { return 2.0 * e * spread; }

double spreadOf(const ImageD& img) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t k = 0; k < img.rgba.size(); ++k) {
    lo = std::min(lo, img.rgba[k]);
    hi = std::max(hi, img.rgba[k]);
  }
  return hi - lo;
}

// Renders `s` in compute (tiles allowed), compute (--no-tile) and fragment mode and hands each
// result to `check(what, linearTapsMayRun, result)`. Linear taps run where a pass is not tiled:
// in a tiled pass the integer taps come from shared memory and the sum is the exact one. Whether
// a pass tiles also depends on its apron fitting shared memory (fp32 tiles are twice the size
// of packed halves), so it is read from the expanded programs.
template <class Check>
void forEachPath(const std::string& chainText, const fx::Image& input, Check&& check) {
  for (bool tile : {true, false}) {
    auto chain = fx::test::chainFromText(chainText, options(tile));
    REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
    bool allTiled = true;
    for (const fx::effect::PassProgram& p :
         fx::effect::withMode(chain.value(), PassMode::compute).programs)
      if (p.tile) allTiled = allTiled && p.tile->active;
    fx::test::forEachMode([&](PassMode mode) {
      if (!tile && mode == PassMode::fragment) return;  // fragment passes never tile
      auto r = fx::test::renderChain(chain.value(), input, mode);
      REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
      const bool bilinear = !(tile && allTiled && mode == PassMode::compute);
      check(fx::test::modeName(mode) + (tile ? "" : " untiled"), bilinear, r.value());
    });
  }
}

// Every pixel against the reference of the setting: fp32's 1e-4 (test_gaussian_blur.cpp) plus,
// where linear taps ran, linearBound for this GPU's filter.
void checkSetting(const fx::Image& input, double sigma, const Setting& s) {
  forEachPath(
      gaussianQualityChainJson(sigma, s), input,
      [&](const std::string& how, bool bilinear, const RenderResult& r) {
        const ImageD in = fx::ref::toDouble(r.input);
        const ImageD ref = fx::ref::gaussianBlur(in, sigma, s.quality());
        const double tol =
            1e-4 + (s.quality().linear && bilinear
                        ? linearBound(gaussianQualityFilterStep(std::max(in.width, in.height)),
                                      spreadOf(in))
                        : 0.0);
        const Diff d = fx::test::compareRef(r.output, ref);
        fx::test::reportDiff("gaussian " + s.name() + " sigma " + std::to_string(sigma) + " " +
                                 std::to_string(in.width) + "x" + std::to_string(in.height) + " " +
                                 how + " (tol " + std::to_string(tol) + ")",
                             d);
        CHECK(!d.nonFinite);
        CHECK_MESSAGE(d.maxAbs <= tol, s.name() << " sigma " << sigma << " " << how << ": "
                                                << d.maxAbs << " at " << d.x << "," << d.y);
      });
}

}  // namespace

TEST_CASE("gaussian_blur quality: each setting matches its reference (fp32, every path)") {
  // Noise in [-1, 2): every pixel differs from its neighbours, so a wrong weight, offset or
  // border shows. sigma 0.6 (radius 2 or 3), 2.5 (8 or 10, even) and 7 (21 or 28).
  const fx::Image input = fx::test::noiseImage(97, 64, 7, -1.0f, 2.0f);
  for (const Setting& s : kSettings)
    for (double sigma : {0.6, 2.5, 7.0}) checkSetting(input, sigma, s);
}

TEST_CASE("gaussian_blur quality: 1x1 and odd sizes, kernels wider than the image") {
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {67, 33}, {1, 64}}) {
    const fx::Image input = fx::test::noiseImage(w, h, uint32_t(w * 100 + h), 0.0f, 4.0f);
    for (const Setting& s : kSettings)
      for (double sigma : {1.5, 20.0}) checkSetting(input, sigma, s);
  }
}

TEST_CASE("gaussian_blur quality: the reference's linear taps are the exact kernel's") {
  // Exact filtering: the pairs fold back into the integer taps, to double rounding. The 8-bit
  // rounded model (2^-9 per fraction) must move the result, and by no more than linearBound.
  const ImageD in = fx::ref::toDouble(fx::test::noiseImage(61, 40, 5, -1.0f, 2.0f));
  for (bool four : {false, true})
    for (double sigma : {0.6, 3.0, 9.5}) {
      GaussianQuality exact, linear;
      exact.fourSigma = linear.fourSigma = four;
      linear.linear = true;
      const ImageD a = fx::ref::gaussianBlur(in, sigma, exact);
      const ImageD b = fx::ref::gaussianBlur(in, sigma, linear);
      double same = 0.0;
      for (size_t k = 0; k < a.rgba.size(); ++k)
        same = std::max(same, std::abs(a.rgba[k] - b.rgba[k]));
      CHECK_MESSAGE(same <= 1e-12, same);
      linear.filter = fx::ref::roundedTapFilter8;
      const ImageD hw = fx::ref::gaussianBlur(in, sigma, linear);
      double moved = 0.0;
      for (size_t k = 0; k < a.rgba.size(); ++k)
        moved = std::max(moved, std::abs(a.rgba[k] - hw.rgba[k]));
      CHECK(moved > 0.0);
      CHECK_MESSAGE(moved <= linearBound(std::ldexp(1.0, -9), spreadOf(in)), moved);
    }
}

TEST_CASE("gaussian_blur quality: 3sigma against 4sigma at a hard edge of contrast 4") {
  // The 4sigma kernel adds the taps between 3 sigma and 4 sigma, about 0.27% of its mass; at a
  // step from 0 to 4 the two differ by at most 3.4e-3 near it (numpy, sigma 4: the "4e-3" of
  // issue 13). The GPU difference must be the reference's, within twice the fp32 bound.
  fx::Image input = fx::test::flatImage(96, 8, 0.0f, 0.0f, 0.0f, 1.0f);
  for (int y = 0; y < 8; ++y)
    for (int x = 48; x < 96; ++x) input.pixel(x, y)[0] = input.pixel(x, y)[1] = 4.0f;
  const double sigma = 4.0;
  const ImageD in = fx::ref::toDouble(input);
  GaussianQuality four;
  four.fourSigma = true;
  const ImageD r3 = fx::ref::gaussianBlur(in, sigma), r4 = fx::ref::gaussianBlur(in, sigma, four);
  double refDiff = 0.0;
  for (size_t k = 0; k < r3.rgba.size(); ++k)
    refDiff = std::max(refDiff, std::abs(r3.rgba[k] - r4.rgba[k]));
  fx::test::reportDiff("gaussian 3sigma vs 4sigma at an edge of 4 (reference)",
                       {refDiff, 0, 0, 0, 0, false});
  CHECK(refDiff > 3e-3);
  CHECK(refDiff < 4e-3);
  auto c3 = fx::test::chainFromText(gaussianQualityChainJson(sigma, {"exact", "3sigma"}),
                                    fx::test::fp32Options());
  auto c4 = fx::test::chainFromText(gaussianQualityChainJson(sigma, {"exact", "4sigma"}),
                                    fx::test::fp32Options());
  REQUIRE(c3.ok());
  REQUIRE(c4.ok());
  fx::test::forEachMode([&](PassMode mode) {
    auto a = fx::test::renderChain(c3.value(), input, mode);
    auto b = fx::test::renderChain(c4.value(), input, mode);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    double worst = 0.0;
    for (int y = 0; y < input.height; ++y)
      for (int x = 0; x < input.width; ++x)
        for (int c = 0; c < 4; ++c) {
          const double g = double(b->output.pixel(x, y)[c]) - double(a->output.pixel(x, y)[c]);
          worst = std::max(worst, std::abs(g - (r4.at(x, y, c) - r3.at(x, y, c))));
        }
    CHECK_MESSAGE(worst <= 2e-4, worst);
  });
}

TEST_CASE(
    "gaussian_blur quality: the fast settings stay within 1/255 of exact 4sigma on a smooth "
    "input") {
  // A smooth picture in [0.1, 0.9] (gradients below 0.05 per pixel): the linear taps' fraction
  // error moves a pair by e w |a - b| <= e w 0.05, and the taps past 3 sigma add values close to
  // the centre's. Half resolution is within 0.4 steps inside, but at the border its clamp
  // repeats the half image's edge texel, centred one pixel in, where the full blur repeats the
  // edge pixel itself: numpy puts that at 4.6 steps at a corner, 1.0 at 4 pixels in and 0.43 at
  // 6, so half resolution is compared 6 pixels in. The references say by how much; each GPU
  // setting must be within 1e-4 plus its filter bound of its reference's difference, and the
  // reference within 1/255 of exact 4sigma.
  fx::Image input = fx::test::flatImage(128, 72, 0.0f);
  for (int y = 0; y < input.height; ++y)
    for (int x = 0; x < input.width; ++x)
      for (int c = 0; c < 4; ++c)
        input.pixel(x, y)[c] = float(0.5 + 0.2 * std::sin(0.11 * x + c) * std::cos(0.07 * y) +
                                     0.2 * std::sin(0.05 * (x + y)));
  const double sigma = 5.0;
  const ImageD in = fx::ref::toDouble(input);
  GaussianQuality best;
  best.fourSigma = true;
  const ImageD exact4 = fx::ref::gaussianBlur(in, sigma, best);
  for (const Setting& s : kSettings) {
    const int m = s.quality().half ? 6 : 0;
    auto inside = [&](auto&& value) {
      double worst = 0.0;
      for (int y = m; y < in.height - m; ++y)
        for (int x = m; x < in.width - m; ++x)
          for (int c = 0; c < 4; ++c)
            worst = std::max(worst, std::abs(value(x, y, c) - exact4.at(x, y, c)));
      return worst;
    };
    const ImageD ref = fx::ref::gaussianBlur(in, sigma, s.quality());
    const double refDiff = inside([&](int x, int y, int c) { return ref.at(x, y, c); });
    fx::test::reportDiff("gaussian smooth " + s.name() + " reference vs exact/4sigma (steps)",
                         {refDiff * 255, 0, 0, 0, 0, false});
    CHECK_MESSAGE(refDiff <= 1.0 / 255.0, s.name() << ": " << refDiff * 255 << " steps");
    forEachPath(gaussianQualityChainJson(sigma, s), input,
                [&](const std::string& how, bool bilinear, const RenderResult& r) {
                  const double tol = 1e-4 + (s.quality().linear && bilinear
                                                 ? linearBound(gaussianQualityFilterStep(128), 0.1)
                                                 : 0.0);
                  const double d =
                      inside([&](int x, int y, int c) { return double(r.output.pixel(x, y)[c]); });
                  CHECK_MESSAGE(d <= refDiff + tol, s.name() << " " << how << ": " << d);
                  CHECK(d <= 1.0 / 255.0);
                });
  }
}

TEST_CASE("gaussian_blur quality: sigma 0 and 1e-6 are the identity at full resolution") {
  // Radius 0 in both truncations: the centre weight 1 and a division by 1, both exact. At half
  // resolution sigma 0 leaves the downsample and the upsample, which the reference has too
  // (checked with the other settings above and here at sigma 0).
  const fx::Image input = fx::test::noiseImage(67, 33, 3, -5.0f, 5.0f);
  for (const Setting& s : kSettings)
    for (double sigma : {0.0, 1e-6}) {
      CAPTURE(s.name());
      CAPTURE(sigma);
      if (s.quality().half) {
        checkSetting(input, sigma, s);
        continue;
      }
      auto chain =
          fx::test::chainFromText(gaussianQualityChainJson(sigma, s), fx::test::fp32Options());
      REQUIRE(chain.ok());
      fx::test::checkIdentity(chain.value(), input);
    }
}

TEST_CASE("gaussian_blur quality: NaN and Inf spread over the kernel's square, as exact does") {
  // The blur does not sanitise: a NaN or Inf pixel makes every output whose kernel covers it
  // non-finite, the (2R+1)^2 square around it, and nothing else. A bilinear fetch of linear taps
  // reads a 2x2 footprint and may give a texel of weight 0 its say (0 * Inf is NaN; whether a
  // filter skips zero weights is not specified, llvmpipe does not): the last tap of an odd
  // radius reaches one texel further along the pass, and every fetch one row (h) or column (v)
  // across it, so with linear taps the square may be up to two pixels wider.
  // At half resolution the bad texel's 2x2 mean is bad, the half blur spreads it R/2 half
  // texels, and the upsample's taps reach one more: non-finite at the pixel itself, finite
  // beyond 2 (R_half + slack) + 3 pixels.
  fx::Image input = fx::test::noiseImage(64, 48, 9, 0.0f, 1.0f);
  input.pixel(20, 15)[0] = std::numeric_limits<float>::quiet_NaN();
  input.pixel(45, 30)[1] = std::numeric_limits<float>::infinity();
  const double sigma = 1.5;
  for (const Setting& s : kSettings) {
    const double kernelSigma = s.quality().half ? sigma / 2 : sigma;
    const int radius = int(s.quality().fourSigma ? fx::ref::gaussianWeights4(kernelSigma).size()
                                                 : fx::ref::gaussianWeights(kernelSigma).size()) -
                       1;
    forEachPath(gaussianQualityChainJson(sigma, s), input,
                [&](const std::string& how, bool bilinear, const RenderResult& r) {
                  CAPTURE(s.name());
                  CAPTURE(how);
                  const int slack = s.quality().linear && bilinear ? 2 : 0;
                  const bool half = s.quality().half;
                  const int inner = half ? 0 : radius;
                  const int outer = half ? 2 * (radius + slack) + 3 : radius + slack;
                  auto within = [](int x, int y, int cx, int cy, int d) {
                    return std::abs(x - cx) <= d && std::abs(y - cy) <= d;
                  };
                  for (int y = 0; y < input.height; ++y)
                    for (int x = 0; x < input.width; ++x) {
                      const float* p = r.output.pixel(x, y);
                      const bool nanHere = !std::isfinite(p[0]), infHere = !std::isfinite(p[1]);
                      if (within(x, y, 20, 15, inner))
                        CHECK(nanHere);
                      else if (!within(x, y, 20, 15, outer))
                        CHECK(!nanHere);
                      if (within(x, y, 45, 30, inner))
                        CHECK(infHere);
                      else if (!within(x, y, 45, 30, outer))
                        CHECK(!infHere);
                      CHECK(std::isfinite(p[2]));
                    }
                });
  }
}

TEST_CASE("gaussian_blur quality: resolution picks the passes (\"when\") and half-size textures") {
  // full: h and v, as before the setting existed. half: down to floor(size / 2), h_half and
  // v_half there, up at full size; the kernel of the half passes is sigma / 2.
  const fx::Image input = fx::test::noiseImage(67, 33, 1);
  for (const char* resolution : {"full", "half"}) {
    const Setting s{"exact", "3sigma", resolution};
    auto chain = fx::test::chainFromText(gaussianQualityChainJson(3.0, s), fx::test::fp32Options());
    REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
    fx::test::renderEachMode(chain.value(), input, [&](PassMode, const RenderResult& r) {
      std::vector<std::string> names;
      for (const auto& p : r.passes) names.push_back(p.name);
      if (s.quality().half)
        CHECK(names == std::vector<std::string>{"gaussian_blur/down", "gaussian_blur/h_half",
                                                "gaussian_blur/v_half", "gaussian_blur/up"});
      else
        CHECK(names == std::vector<std::string>{"gaussian_blur/h", "gaussian_blur/v"});
    });
    if (!s.quality().half) continue;
    const fx::effect::PassProgram* h = fx::test::findProgram(chain.value(), "gaussian_blur/h_half");
    REQUIRE(h != nullptr);
    for (const fx::effect::UniformValue& u : h->uniforms)
      if (u.name == "gauss_half_radius")
        CHECK(int(u.v[0]) == int(fx::ref::gaussianWeights(1.5).size()) - 1);
  }
}

TEST_CASE("gaussian_blur quality: \"when\" must name an enum parameter and its choices") {
  // The errors of the pass key gaussian_blur's resolution relies on, at the `when` value.
  auto problems = [](const std::string& when) {
    const std::string text =
        R"({"params": {"sigma": {"type": "float", "default": 1}, "resolution": {"type": "enum",
           "choices": ["full", "half"], "default": "full"}},
           "passes": [{"name": "a", "shader": "half_down.glsl", "when": )" +
        when + "}]}";
    auto doc =
        fx::json::Document::parse(text, fx::test::repoPath("effects/gaussian_blur/when_test.json"));
    REQUIRE(doc.ok());
    auto effect = fx::effect::parseEffect(doc.value());
    if (!effect) return fx::errorText(effect);
    const fx::Status st = fx::effect::checkEffectReferences(effect.value());
    return st ? std::string() : fx::errorText(st);
  };
  CHECK(problems(R"({"resolution": "half"})").empty());
  CHECK(problems(R"({"resolution": ["full", "half"]})").empty());
  CHECK(problems(R"({"sigma": "half"})").find("'sigma' is not an enum parameter") !=
        std::string::npos);
  CHECK(problems(R"({"resolution": "quarter"})")
            .find("runs when 'resolution' is 'quarter', which is not one of its choices") !=
        std::string::npos);
  CHECK(problems(R"({"resolution": "half", "sigma": "full"})").find("one member") !=
        std::string::npos);
}
