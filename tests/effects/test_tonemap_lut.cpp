// tonemap's curve "lut" (a baked 1D LUT of the operator's per-channel curve over log2 of the
// exposed value) against tests/reference/tonemap.h: the GPU against the reference's emulation of
// the LUT path, the emulation against the analytic curve within a bound derived from the
// curve's second derivative, the GPU against the analytic reference within that bound carried
// through the operator's last steps, the hard inputs as the analytic path treats them, and the
// plan (the bake pass only for curve lut; the analytic tonemap still fuses). Both modes.
#include <cstring>
#include <limits>

#include "tests/effects/color_test_util.h"
#include "tests/reference/tonemap.h"

namespace {

using fx::effect::PassMode;
using fx::ref::Tonemap;
using fx::ref::TonemapParams;
using fx::test::RenderResult;

// pbr_neutral is not per channel and stays analytic with curve lut; the others are baked.
const Tonemap kBaked[] = {Tonemap::reinhard,       Tonemap::reinhard_extended,
                          Tonemap::aces_narkowicz, Tonemap::aces_hill,
                          Tonemap::hable,          Tonemap::agx};
const int kSizes[] = {256, 1024, 4096};

std::string curveChainText(const TonemapParams& p, const char* format) {
  std::ostringstream s;
  s.precision(17);
  s << R"({"effects": [{"effect": "tonemap", "params": {"operator": ")" << tonemapName(p.op)
    << R"(", "exposure": )" << p.exposure << R"(, "white": )" << p.white << R"(, "hable_white": )"
    << p.hableWhite << R"(, "curve": ")" << (p.lutSize > 0 ? "lut" : "analytic") << "\"";
  if (p.lutSize > 0) s << R"(, "lut_size": )" << p.lutSize;
  s << R"(}}], "output_format": ")" << format << "\"}";
  return s.str();
}

fx::effect::ExpandedChain curveTonemapChain(const TonemapParams& p, const char* format) {
  fx::effect::ExpandOptions options;
  options.fp32 = true;
  auto chain = fx::test::chainFromText(curveChainText(p, format), options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

TonemapParams lutParams(Tonemap op, int size, double exposure = 0.0) {
  TonemapParams p;
  p.op = op;
  p.exposure = float(exposure);
  p.white = 4.0;
  p.hableWhite = float(11.2);
  p.lutSize = size;
  return p;
}

// The bound on |LUT emulation - curve| over the LUT's domain, per cell of width h = 24/(N-1)
// stops: linear interpolation of f(2^u) errs by at most h^2/8 max |f''(u)| on the cell. f'' is
// estimated by second differences on 32 sub-steps of the cell (a kink, where a curve clamps,
// shows as a large f'' and the bound stays an upper one there).
double interpBound(const TonemapParams& p) {
  const int n = p.lutSize, sub = 32;
  const double h = (fx::ref::kLutMaxStops - fx::ref::kLutMinStops) / (n - 1), d = h / sub;
  auto f = [&](double u) { return fx::ref::lutCurve(p, std::exp2(u)); };
  double worst = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const double u0 = fx::ref::kLutMinStops + i * h;
    double m2 = 0;
    for (int k = 0; k <= sub; ++k) {
      const double u = u0 + k * d;
      m2 = std::max(m2, std::abs(f(u + d) - 2.0 * f(u) + f(u - d)) / (d * d));
    }
    worst = std::max(worst, h * h / 8.0 * m2);
  }
  return worst;
}

// Below the domain (x < 2^-12) the LUT is linear in x between f(0) and f(2^-12); above it (up
// to 65504, the clamp) it is the last node. The largest departure of each from the curve, on a
// fine grid (the curves are monotonic, so between grid points nothing larger hides).
double tailBound(const TonemapParams& p) {
  const double lo = std::exp2(fx::ref::kLutMinStops), hi = std::exp2(fx::ref::kLutMaxStops);
  double worst = 0;
  for (int k = 0; k <= 4096; ++k) {
    const double x = lo * k / 4096.0;
    worst = std::max(worst, std::abs(fx::ref::lutAt(p, x) - fx::ref::lutCurve(p, x)));
    const double xa = hi * std::pow(fx::ref::kHalfMax / hi, k / 4096.0);
    worst = std::max(worst, std::abs(fx::ref::lutAt(p, xa) - fx::ref::lutCurve(p, xa)));
  }
  return worst;
}

// The slope of the sRGB OETF at y >= 0: 12.92 on its linear segment, decreasing above.
double oetfSlope(double y) {
  return y <= 0.0031308 ? 12.92 : 1.055 / 2.4 * std::pow(y, 1.0 / 2.4 - 1.0);
}

// How an error e in the baked curve's output can move the encoded output at a pixel whose
// linear display value is y (per channel): through the output matrix (its largest absolute row
// sum: 2.2095 for Hill's, 1.3948 for AgX's outset), AgX's power 2.2 (slope 2.2 v^1.2 at the
// largest v the error allows), the clamp (1-Lipschitz) and the OETF, whose slope falls with y,
// so it is taken at the smallest y the error allows.
double encodedBound(const TonemapParams& p, double e, double y, double v) {
  double ey = e;
  if (p.op == Tonemap::aces_hill) ey = 2.2095 * e;
  if (p.op == Tonemap::agx) ey = 2.2 * std::pow(std::max(v, 0.0) + 1.3948 * e, 1.2) * 1.3948 * e;
  return oetfSlope(std::max(y - ey, 0.0)) * ey;
}

// The AgX outset value before its power (for encodedBound), from the analytic reference.
double agxOutset(const TonemapParams& p, const float* px, int c) {
  fx::ref::Rgb x;
  for (size_t i = 0; i < 3; ++i) {
    const double v = px[i];
    x[i] = std::isnan(v) ? 0.0
                         : std::min(std::clamp(v, 0.0, fx::ref::kHalfMax) * std::exp2(p.exposure),
                                    fx::ref::kHalfMax);
  }
  fx::ref::Rgb v = fx::ref::mul3(fx::ref::kAgxInset, x);
  for (double& k : v) k = fx::ref::agxSigmoid(k);
  return fx::ref::mul3(fx::ref::kAgxOutset, v)[size_t(c)];
}

// Whether every exposed channel of the pixel lies in the LUT's domain [2^-12, 2^12].
bool inDomain(const TonemapParams& p, const float* px) {
  for (int c = 0; c < 3; ++c) {
    const double v = px[c];
    const double x =
        std::isnan(v) ? 0.0 : std::clamp(v, 0.0, fx::ref::kHalfMax) * std::exp2(p.exposure);
    if (!(x >= std::exp2(fx::ref::kLutMinStops) && x <= std::exp2(fx::ref::kLutMaxStops)))
      return false;
  }
  return true;
}

// The hardware filter's weight quantisation (q = 2^-7, see test_color_grade.cpp) moves a tap by
// q times the step between neighbouring nodes; llvmpipe weights float textures in fp32 (0).
double filterBound(const TonemapParams& p) {
  if (fx::test::isLlvmpipe()) return 0.0;
  const int n = p.lutSize;
  const double h = (fx::ref::kLutMaxStops - fx::ref::kLutMinStops) / (n - 1);
  double step = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const double u = fx::ref::kLutMinStops + i * h;
    step = std::max(step, std::abs(fx::ref::lutCurve(p, std::exp2(u + h)) -
                                   fx::ref::lutCurve(p, std::exp2(u))));
  }
  return step / 128.0;
}

// The GPU's nodes and taps in fp32: the curve values (up to 1.02) from fp32 exp2 and divisions
// and a lerp of two of them carry a few ulp, 8 ulp at 1 being 1e-6. Aces_hill's output matrix
// (coefficients up to 1.6 of either sign) turns that into an absolute error of its dark
// outputs, so it is carried through encodedBound like the other errors of the curve.
constexpr double kFp32Curve = 1e-6;

}  // namespace

TEST_CASE("tonemap lut: the LUT emulation stays within the derived bound of the curve") {
  // On the CPU, in double: over the domain the emulation (fx::ref::lutAt) may differ from the
  // curve by at most interpBound (h^2/8 max |f''|), checked on 8 points per cell. The bound
  // falls as h^2, so 4096 nodes are ~250x closer than 256.
  for (Tonemap op : kBaked)
    for (int n : kSizes) {
      const TonemapParams p = lutParams(op, n);
      const double bound = interpBound(p);
      const std::string name = tonemapName(op);
      CAPTURE(name);
      CAPTURE(n);
      double worst = 0;
      for (int k = 0; k <= 8 * (n - 1); ++k) {
        const double u = fx::ref::kLutMinStops +
                         (fx::ref::kLutMaxStops - fx::ref::kLutMinStops) * k / (8.0 * (n - 1));
        const double x = std::exp2(u);
        worst = std::max(worst, std::abs(fx::ref::lutAt(p, x) - fx::ref::lutCurve(p, x)));
      }
      MESSAGE(name << " " << n << ": max |lut - curve| " << worst << ", bound " << bound
                   << ", tails " << tailBound(p));
      CHECK(worst <= bound);
      CHECK(bound > 0.0);
    }
}

TEST_CASE("tonemap lut: the GPU matches the reference's LUT emulation") {
  // The same LUT, nodes and rules in double (fx::ref::tonemap with lutSize). The GPU's nodes
  // are fp32 exp2 and curve values (~1e-6 relative) and its taps are fp32-weighted on llvmpipe,
  // so into rgba32f the encoded output is within the analytic path's fp32 tolerance, 1e-5
  // relative to max(|ref|, 0.1), plus kFp32Curve carried through the operator's last steps (the
  // dark outputs of aces_hill's matrix are absolute, not relative, errors). On hardware the
  // filter quantises its weight (q = 2^-7, see test_color_grade.cpp), moving a tap by q times
  // the step between nodes, carried through the operator's last steps the same way.
  const fx::Image input = fx::test::logNoiseImage(64, 48, 8, 1e-6, 2e4);
  for (Tonemap op : kBaked)
    for (int n : kSizes) {
      const TonemapParams p = lutParams(op, n, -0.3);
      const std::string name = tonemapName(op);
      CAPTURE(name);
      CAPTURE(n);
      const double filter = filterBound(p) + kFp32Curve;
      const auto chain = curveTonemapChain(p, "rgba32f");
      fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
        const auto w =
            fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
              const float* px = r.input.pixel(x, y);
              *ref = fx::ref::tonemap(p, px)[size_t(c)];
              const double lin = fx::srgbToLinear(*ref);
              const double v = p.op == Tonemap::agx ? agxOutset(p, px, c) : 0.0;
              return std::abs(g - *ref) /
                     (1e-5 * std::max(std::abs(*ref), 0.1) + encodedBound(p, filter, lin, v));
            });
        MESSAGE(name << " " << n << " " << fx::test::modeName(mode) << ": " << w.str());
        CHECK_MESSAGE(w.err <= 1.0, w.str());
      });
    }
}

TEST_CASE("tonemap lut: the GPU matches the analytic curve within the derived bound") {
  // lut against the analytic reference (curve analytic): per channel the baked curve errs by at
  // most interpBound inside the domain, plus tailBound for a pixel with a channel outside it
  // (the input matrices of aces_hill and agx have positive rows summing to 1, so their values
  // lie between the pixel's smallest and largest channel), plus the hardware filter term; carried
  // to the encoded output by encodedBound, plus fp32's 1e-5 relative.
  const fx::Image input = fx::test::logNoiseImage(64, 48, 9, 1e-6, 2e4);
  for (Tonemap op : kBaked)
    for (int n : kSizes) {
      const TonemapParams p = lutParams(op, n, 0.5);
      TonemapParams analytic = p;
      analytic.lutSize = 0;
      const std::string name = tonemapName(op);
      CAPTURE(name);
      CAPTURE(n);
      const double inside = interpBound(p) + filterBound(p) + kFp32Curve;
      const double outside = inside + tailBound(p);
      const auto chain = curveTonemapChain(p, "rgba32f");
      fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
        double worst = 0;
        const auto w =
            fx::test::worstOf(r.output, 3, [&](int x, int y, int c, double g, double* ref) {
              const float* px = r.input.pixel(x, y);
              *ref = fx::ref::tonemap(analytic, px)[size_t(c)];
              worst = std::max(worst, std::abs(g - *ref));
              const double lin = fx::srgbToLinear(*ref);
              const double v = p.op == Tonemap::agx ? agxOutset(p, px, c) : 0.0;
              const double e = inDomain(p, px) ? inside : outside;
              return std::abs(g - *ref) /
                     (1e-5 * std::max(std::abs(*ref), 0.1) + encodedBound(p, e, lin, v));
            });
        MESSAGE(name << " " << n << " " << fx::test::modeName(mode) << ": max encoded error "
                     << worst << ", curve bound " << inside << " (" << outside
                     << " outside the domain); " << w.str());
        CHECK_MESSAGE(w.err <= 1.0, w.str());
      });
    }
}

TEST_CASE("tonemap lut: NaN, Inf, negatives and 0 are treated as the analytic path does") {
  // Sanitising and exposure come before the curve and are shared, so NaN, negatives and -Inf
  // are 0, which the LUT maps to the curve at 0 exactly (its linear segment starts there): the
  // same encoded 0 as the analytic path, bit for bit; +Inf is the clamped 65504 like 7e4 and
  // 1e6. Everything is finite and in [0, 1]; alpha is the analytic path's, exactly.
  fx::Image input = fx::test::blankImage(int(std::size(fx::test::kHardValues)), 4);
  for (int x = 0; x < input.width; ++x) {
    const float v = fx::test::kHardValues[x];
    const float rows[4][4] = {{v, v, v, 1.0f},
                              {v, 0.5f, 0.25f, fx::test::kNaN},
                              {2.0f, v, 0.1f, v},
                              {0.05f, 0.3f, v, -1.0f}};
    for (int y = 0; y < 4; ++y) std::memcpy(input.pixel(x, y), rows[y], sizeof rows[y]);
  }
  for (Tonemap op : kBaked) {
    const TonemapParams p = lutParams(op, 1024);
    TonemapParams analytic = p;
    analytic.lutSize = 0;
    const std::string name = tonemapName(op);
    CAPTURE(name);
    const auto lutChain = curveTonemapChain(p, "rgba32f");
    const auto refChain = curveTonemapChain(analytic, "rgba32f");
    fx::test::forEachMode([&](PassMode mode) {
      auto a = fx::test::renderChain(lutChain, input, mode);
      auto b = fx::test::renderChain(refChain, input, mode);
      REQUIRE(a.ok());
      REQUIRE(b.ok());
      bool inRange = true;
      for (float v : a->output.rgba) inRange &= v >= 0.0f && v <= 1.0f;  // false for NaN
      CHECK(inRange);
      for (int x = 0; x < input.width; ++x) {
        const float v = fx::test::kHardValues[x];
        for (int y = 0; y < 4; ++y) CHECK(a->output.pixel(x, y)[3] == b->output.pixel(x, y)[3]);
        if (std::isnan(v) || v <= 0.0f)
          for (int c = 0; c < 3; ++c) {
            CHECK(a->output.pixel(x, 0)[c] == a->output.pixel(0, 0)[c]);
            CHECK(a->output.pixel(x, 0)[c] == b->output.pixel(x, 0)[c]);
          }
        for (int c = 0; c < 3; ++c) {
          CHECK(a->output.pixel(14, 0)[c] == a->output.pixel(10, 0)[c]);
          CHECK(a->output.pixel(11, 0)[c] == a->output.pixel(10, 0)[c]);
        }
      }
    });
  }
}

TEST_CASE("tonemap lut: the bake pass runs only for curve lut, and analytic still fuses") {
  // The bake pass runs "when" curve is lut: none for analytic (the effect stays pointwise and
  // fuses into the grade before it), one 4096x1 rgba32f bake for lut.
  for (const char* curve : {"analytic", "lut"}) {
    CAPTURE(curve);
    auto chain = fx::test::chainFromText(
        std::string(R"({"effects": [{"effect": "color_grade"}, {"effect": "tonemap", )") +
        R"("params": {"curve": ")" + curve + R"("}}]})");
    REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
    const bool lut = std::string(curve) == "lut";
    bool bake = false, fused = false;
    for (const auto& pass : chain->graph.passes) {
      bake |= pass.name == "tonemap/bake";
      fused |= pass.fused.size() == 2;
    }
    CHECK(bake == lut);
    CHECK(fused == !lut);
  }
}

TEST_CASE("tonemap lut: pbr_neutral stays analytic with curve lut") {
  const fx::Image input = fx::test::logNoiseImage(33, 17, 12, 1e-4, 1e3);
  TonemapParams p = lutParams(Tonemap::pbr_neutral, 256);
  TonemapParams analytic = p;
  analytic.lutSize = 0;
  fx::test::renderEachMode(
      curveTonemapChain(p, "rgba32f"), input, [&](PassMode, const RenderResult& r) {
        const auto w = fx::test::relativeError(
            r.output,
            [&](int x, int y, int c) {
              return fx::ref::tonemap(analytic, r.input.pixel(x, y))[size_t(c)];
            },
            0.1, 3);
        CHECK_MESSAGE(w.err <= 1e-5, w.str());
      });
}
