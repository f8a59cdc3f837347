// tonemap against tests/reference/tonemap.h: every operator, both execution modes, into the
// default rgba8 output (<= 1 LSB) and into rgba32f (the curve itself), plus the hard inputs.
#include <cstring>
#include <limits>

#include "tests/effects/color_test_util.h"
#include "tests/reference/tonemap.h"

namespace {

using fx::effect::PassMode;
using fx::ref::Tonemap;
using fx::test::RenderResult;

const Tonemap kOps[] = {Tonemap::reinhard,
                        Tonemap::reinhard_extended,
                        Tonemap::aces_narkowicz,
                        Tonemap::aces_hill,
                        Tonemap::hable,
                        Tonemap::pbr_neutral,
                        Tonemap::agx};

// The chain for one operator; params are rounded to float, as the GPU receives them.
fx::effect::ExpandedChain tonemapChain(const fx::ref::TonemapParams& p, const char* format) {
  std::ostringstream s;
  s.precision(17);
  s << R"({"effects": [{"effect": "tonemap", "params": {"operator": ")" << tonemapName(p.op)
    << R"(", "exposure": )" << p.exposure << R"(, "white": )" << p.white << R"(, "hable_white": )"
    << p.hableWhite << R"(}}], "output_format": ")" << format << "\"}";
  fx::effect::ExpandOptions options;
  options.fp32 = true;
  auto chain = fx::test::chainFromText(s.str(), options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

fx::ref::TonemapParams tonemapFloatParams(fx::ref::TonemapParams p) {
  p.exposure = float(p.exposure);
  p.white = float(p.white);
  p.hableWhite = float(p.hableWhite);
  return p;
}

double refChannel(const fx::ref::TonemapParams& p, const fx::Image& in, int x, int y, int c) {
  const float* px = in.pixel(x, y);
  return c == 3 ? fx::ref::tonemapAlpha(px[3]) : fx::ref::tonemap(p, px)[size_t(c)];
}

// Hard values, as greys and as one channel of a colour.

fx::Image hardImage() {
  const int n = int(std::size(fx::test::kHardValues));
  fx::Image img = fx::test::blankImage(n, 4);
  for (int x = 0; x < n; ++x) {
    const float v = fx::test::kHardValues[x];
    const float rows[4][4] = {{v, v, v, 1.0f},
                              {v, 0.5f, 0.25f, fx::test::kNaN},
                              {2.0f, v, 0.1f, v},
                              {0.05f, 0.3f, v, -1.0f}};
    for (int y = 0; y < 4; ++y) std::memcpy(img.pixel(x, y), rows[y], sizeof rows[y]);
  }
  return img;
}

}  // namespace

TEST_CASE("tonemap: every operator matches its reference into rgba8 within 1 LSB") {
  // Per channel the output is round(255 * srgb(curve(x))): the GPU's float curve and OETF may
  // land on the other side of a rounding boundary, hence 1 LSB and no less.
  const fx::Image input = fx::test::logNoiseImage(64, 48, 7, 1e-4, 2e3);
  for (Tonemap op : kOps) {
    const fx::ref::TonemapParams p = tonemapFloatParams({op, 0.7, 3.0, 8.0});
    const auto chain = tonemapChain(p, "rgba8");
    const std::string opName = tonemapName(op);
    CAPTURE(opName);
    fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
      const auto w = fx::test::lsbError(
          r.output, [&](int x, int y, int c) { return refChannel(p, r.input, x, y, c); });
      MESSAGE(opName << " " << fx::test::modeName(mode) << " rgba8: " << w.str());
      CHECK_MESSAGE(w.err <= 1.0, w.str());
      CHECK(!w.nonFinite);
    });
  }
}

TEST_CASE("tonemap: the encoded curve matches its reference in fp32") {
  // rgba32f output: relative to max(|ref|, 0.1). Near black the error is absolute: the curves
  // subtract constants of their own size there (Hable's E/F = 0.067, PBR Neutral's F90 = 0.04,
  // the ACES fit's 0.000090537 / 0.238081), so fp32 rounding leaves ~1e-7 absolute, which the
  // sRGB segment's slope of 12.92 amplifies; 1e-5 * 0.1 = 1e-6 absolute covers that.
  const double kTol = 1e-5;
  const fx::Image input = fx::test::logNoiseImage(64, 48, 8, 1e-5, 5e3);
  for (Tonemap op : kOps) {
    const fx::ref::TonemapParams p = tonemapFloatParams({op, -0.3, 6.0, 11.2});
    const auto chain = tonemapChain(p, "rgba32f");
    const std::string opName = tonemapName(op);
    CAPTURE(opName);
    fx::test::renderEachMode(chain, input, [&](PassMode mode, const RenderResult& r) {
      const auto w = fx::test::relativeError(
          r.output, [&](int x, int y, int c) { return refChannel(p, r.input, x, y, c); }, 0.1);
      MESSAGE(opName << " " << fx::test::modeName(mode) << " fp32: " << w.str());
      CHECK_MESSAGE(w.err <= kTol, w.str());
    });
  }
}

TEST_CASE("tonemap: 0, negatives, 1e-8, 1e4, fp16 overflow, Inf and NaN give finite [0, 1]") {
  const fx::Image input = hardImage();
  for (Tonemap op : kOps) {
    const fx::ref::TonemapParams p = tonemapFloatParams({op, 0.0, 4.0, 11.2});
    for (const std::string format : {"rgba8", "rgba32f"}) {
      const auto chain = tonemapChain(p, format.c_str());
      const std::string opName = tonemapName(op);
      CAPTURE(opName);
      CAPTURE(format);
      fx::test::renderEachMode(chain, input, [&](PassMode, const RenderResult& r) {
        const fx::Image& out = r.output;
        bool inRange = true;
        for (float v : out.rgba) inRange &= v >= 0.0f && v <= 1.0f;  // false for NaN
        CHECK(inRange);
        const auto w = fx::test::lsbError(
            out, [&](int x, int y, int c) { return refChannel(p, r.input, x, y, c); });
        CHECK_MESSAGE(w.err <= 1.0, w.str());
        // Every operator sends 0 to 0 (aces_hill and agx through their final clamp), and
        // negatives, -Inf and NaN are 0 before the curve: identical to the 0 column.
        for (int x = 0; x < out.width; ++x) {
          const float v = fx::test::kHardValues[x];
          if (!(std::isnan(v) || v <= 0.0f)) continue;
          for (int c = 0; c < 3; ++c) CHECK(out.pixel(x, 0)[c] == out.pixel(0, 0)[c]);
        }
        for (int c = 0; c < 3; ++c) CHECK(out.pixel(0, 0)[c] == 0.0f);
        // 1e-8 is dark: at most 1 LSB; +Inf is the clamped maximum, like 65504 and 7e4.
        for (int c = 0; c < 3; ++c) CHECK(out.pixel(5, 0)[c] <= 1.0f / 255.0f + 1e-6f);
        for (int c = 0; c < 3; ++c) {
          CHECK(out.pixel(14, 0)[c] == out.pixel(10, 0)[c]);
          CHECK(out.pixel(11, 0)[c] == out.pixel(10, 0)[c]);
        }
      });
    }
  }
}

TEST_CASE("tonemap: monotonic on a grey ramp from 1e-8 to 1e4, and per channel for colours") {
  // 256 log-spaced greys, and three colour ramps where one channel varies. On the CPU every
  // operator is non-decreasing in double; on the GPU (fp32 output) up to 2e-6 of float noise.
  const int n = 256;
  fx::Image input = fx::test::blankImage(n, 4);
  for (int x = 0; x < n; ++x) {
    const float v = float(std::pow(10.0, -8.0 + 12.0 * x / (n - 1)));
    const float rows[4][4] = {
        {v, v, v, 1}, {v, 0.3f, 0.1f, 1}, {0.2f, v, 0.6f, 1}, {4, 0.5f, v, 1}};
    for (int y = 0; y < 4; ++y) std::memcpy(input.pixel(x, y), rows[y], sizeof rows[y]);
  }
  for (Tonemap op : kOps) {
    const std::string opName = tonemapName(op);
    CAPTURE(opName);
    const fx::ref::TonemapParams p = tonemapFloatParams({op, 0.0, 4.0, 11.2});
    // Operators that mix channels (matrices, the PBR Neutral offset and desaturation) are only
    // monotonic along the grey axis; the per-channel ones are monotonic in every channel.
    const bool perChannel = op == Tonemap::reinhard || op == Tonemap::reinhard_extended ||
                            op == Tonemap::aces_narkowicz || op == Tonemap::hable;
    const int rows = perChannel ? 4 : 1;
    for (int y = 0; y < rows; ++y) {
      const int c = y == 0 ? 0 : y - 1;
      for (int x = 1; x < n; ++x) {
        const double a = fx::ref::tonemap(p, input.pixel(x - 1, y))[size_t(c)];
        const double b = fx::ref::tonemap(p, input.pixel(x, y))[size_t(c)];
        CHECK_MESSAGE(b >= a, "reference decreases at x=" << x << " row " << y);
      }
    }
    for (int x = 1; x < n; ++x) {  // the grey axis stays grey-ordered in every channel
      const auto a = fx::ref::tonemap(p, input.pixel(x - 1, 0));
      const auto b = fx::ref::tonemap(p, input.pixel(x, 0));
      for (size_t c = 0; c < 3; ++c) CHECK(b[c] >= a[c]);
    }
    const auto chain = tonemapChain(p, "rgba32f");
    fx::test::renderEachMode(chain, input, [&](PassMode, const RenderResult& r) {
      double worstDrop = 0;
      for (int y = 0; y < rows; ++y)
        for (int x = 1; x < n; ++x)
          for (int c = 0; c < 3; ++c) {
            if (y > 0 && c != y - 1) continue;
            worstDrop =
                std::max(worstDrop, double(r.output.pixel(x - 1, y)[c] - r.output.pixel(x, y)[c]));
          }
      CHECK_MESSAGE(worstDrop <= 2e-6, "GPU output decreases by " << worstDrop);
      CHECK(r.output.pixel(0, 0)[0] <= 1e-6f);
      CHECK(r.output.pixel(n - 1, 0)[0] >= 0.9f);  // 1e4 is (near) white for every operator
    });
  }
}

TEST_CASE("tonemap: 1x1 and odd sizes") {
  for (const auto& item : {std::pair{1, 1}, std::pair{37, 19}, std::pair{3, 200}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    const fx::Image input = fx::test::logNoiseImage(w, h, 11, 1e-3, 1e2);
    const fx::ref::TonemapParams p = tonemapFloatParams({Tonemap::agx, 1.0, 4.0, 11.2});
    const auto chain = tonemapChain(p, "rgba8");
    CAPTURE(w);
    CAPTURE(h);
    fx::test::renderEachMode(chain, input, [&](PassMode, const RenderResult& r) {
      const auto e = fx::test::lsbError(
          r.output, [&](int x, int y, int c) { return refChannel(p, r.input, x, y, c); });
      CHECK_MESSAGE(e.err <= 1.0, e.str());
    });
  }
}

TEST_CASE("tonemap: the matrices are transcribed consistently") {
  // AgX outset is the inverse of the inset; Hill's matrices keep greys grey (rows sum to 1).
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += fx::ref::kAgxOutset[i][k] * fx::ref::kAgxInset[k][j];
      CHECK(std::abs(s - (i == j ? 1.0 : 0.0)) < 1e-6);
    }
  for (int i = 0; i < 3; ++i) {
    double in = 0, out = 0;
    for (int k = 0; k < 3; ++k) in += fx::ref::kAcesIn[i][k], out += fx::ref::kAcesOut[i][k];
    CHECK(std::abs(in - 1.0) < 2e-5);
    CHECK(std::abs(out - 1.0) < 2e-5);
  }
}
