// motion_blur_feedback against tests/reference/motion_blur.h: the recurrence over 10 frames of a
// changing input (fp32 and the native rgba16f accumulator), and NaN/Inf/huge pixels that must
// not poison the accumulator, in compute and fragment modes.
#include <limits>

#include "tests/effects/color_test_util.h"
#include "tests/reference/motion_blur.h"

namespace {

using fx::effect::PassMode;
using Outputs = std::vector<fx::Image>;

fx::effect::ExpandedChain feedbackChain(double blend, bool fp32) {
  fx::effect::ExpandOptions options;
  options.fp32 = fp32;
  auto chain = fx::test::chainFromText(
      R"({"effects": [{"effect": "motion_blur_feedback", "params": {"blend": )" +
          std::to_string(blend) + R"(}}], "output_format": "rgba32f"})",
      options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

// A different noise image per frame.
std::vector<fx::Image> frames(int w, int h, int n, float lo, float hi) {
  std::vector<fx::Image> out;
  for (int f = 0; f < n; ++f) out.push_back(fx::test::noiseImage(w, h, uint32_t(100 + f), lo, hi));
  return out;
}

}  // namespace

TEST_CASE("motion_blur_feedback: 10 frames of a changing input match the recurrence (fp32)") {
  // acc_n = mix(x_n, acc_(n-1), blend) in fp32 storage. Each frame adds a few fp32 roundings of
  // values <= 4 and damps the previous error by `blend`: relative to max(|ref|, 0.1), 1e-5.
  const double blend = double(float(0.85));
  const auto chain = feedbackChain(0.85, true);
  const std::vector<fx::Image> inputs = frames(64, 48, 10, -1.0f, 4.0f);
  fx::test::sequenceEachMode(chain, inputs, [&](PassMode mode, const Outputs& out) {
    std::vector<double> acc(inputs[0].rgba.size());
    double worst = 0;
    for (size_t f = 0; f < inputs.size(); ++f) {
      for (size_t k = 0; k < acc.size(); ++k)
        acc[k] = fx::ref::motionBlurStep(inputs[f].rgba[k], acc[k], f > 0, blend);
      const auto w = fx::test::relativeError(
          out[f],
          [&](int x, int y, int c) {
            return acc[(size_t(y) * size_t(inputs[f].width) + size_t(x)) * 4 + size_t(c)];
          },
          0.1);
      CAPTURE(f);
      CHECK_MESSAGE(w.err <= 1e-5, w.str());
      worst = std::max(worst, w.err);
    }
    MESSAGE("feedback fp32 " << fx::test::modeName(mode) << ": worst relative error over 10 frames "
                             << worst);
  });
}

TEST_CASE("motion_blur_feedback: the rgba16f accumulator rounds toward zero like the reference") {
  // The default (no fp32 expansion): the history is rgba16f and every store rounds toward zero
  // (docs/gl-notes.md). The reference stores the same way; the GPU's fp32 mix may still land on the
  // other side of an fp16 step, so each frame allows one fp16 ulp more, damped by `blend`.
  const double blend = double(float(0.6));
  const auto chain = feedbackChain(0.6, false);
  const std::vector<fx::Image> inputs = frames(40, 30, 10, -2.0f, 3.0f);
  fx::test::sequenceEachMode(chain, inputs, [&](PassMode mode, const Outputs& out) {
    std::vector<double> acc(inputs[0].rgba.size()), tol(acc.size(), 0.0);
    double worst = 0;
    for (size_t f = 0; f < inputs.size(); ++f) {
      for (size_t k = 0; k < acc.size(); ++k) {
        acc[k] = fx::ref::halfRoundTowardZero(
            fx::ref::motionBlurStep(inputs[f].rgba[k], acc[k], f > 0, blend));
        tol[k] = tol[k] * blend + fx::ref::halfUlp(acc[k]);
      }
      const auto w = fx::test::worstOf(out[f], 4, [&](int x, int y, int c, double g, double* ref) {
        const size_t k = (size_t(y) * size_t(inputs[f].width) + size_t(x)) * 4 + size_t(c);
        *ref = acc[k];
        return std::abs(g - *ref) / tol[k];
      });
      CAPTURE(f);
      CHECK_MESSAGE(w.err <= 1.0, w.str());
      worst = std::max(worst, w.err);
    }
    MESSAGE("feedback rgba16f " << fx::test::modeName(mode) << ": worst error " << worst
                                << " of the accumulated ulp bound");
  });
}

TEST_CASE("motion_blur_feedback: NaN, Inf, 1e6 and 70000 do not poison the accumulator") {
  // Bad pixels on a few frames of an otherwise smooth input; both precisions. Every output
  // stays finite and within +-65504 on every frame, the good pixels match the reference, and
  // the bad pixels follow the documented rule (non-finite keeps the accumulated value, finite
  // values clamp to +-65504).
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int w = 33, h = 17;
  std::vector<fx::Image> inputs = frames(w, h, 8, 0.0f, 1.0f);
  const float bad[] = {nan, inf, -inf, 1e6f, 7e4f, -7e4f, 65504.0f, 3e38f};
  for (size_t f = 0; f < inputs.size(); ++f)
    for (size_t b = 0; b < std::size(bad); ++b) {
      if ((f + b) % 3 == 2) continue;  // each bad pixel is good on some frames
      float* px = inputs[f].pixel(int(3 * b + 1), int(b % size_t(h)));
      px[b % 4] = bad[b];
      px[(b + 1) % 4] = bad[(b + 3) % std::size(bad)];
    }
  for (bool fp32 : {true, false}) {
    const double blend = double(float(0.9));
    const auto chain = feedbackChain(0.9, fp32);
    CAPTURE(fp32);
    fx::test::sequenceEachMode(chain, inputs, [&](PassMode, const Outputs& out) {
      std::vector<double> acc(inputs[0].rgba.size()), tol(acc.size(), 0.0);
      for (size_t f = 0; f < inputs.size(); ++f) {
        CAPTURE(f);
        for (size_t k = 0; k < acc.size(); ++k) {
          const double step = fx::ref::motionBlurStep(inputs[f].rgba[k], acc[k], f > 0, blend);
          acc[k] = fp32 ? double(float(step)) : fx::ref::halfRoundTowardZero(step);
          tol[k] = tol[k] * blend +
                   (fp32 ? 1e-6 * std::max(std::abs(acc[k]), 0.1) : fx::ref::halfUlp(acc[k]));
        }
        const fx::Image& img = out[f];
        bool finite = true;
        for (float v : img.rgba) finite &= std::isfinite(v) && std::abs(v) <= 65504.0f;
        CHECK(finite);
        const auto e = fx::test::worstOf(img, 4, [&](int x, int y, int c, double g, double* ref) {
          const size_t k = (size_t(y) * size_t(w) + size_t(x)) * 4 + size_t(c);
          *ref = acc[k];
          return std::abs(g - *ref) / tol[k];
        });
        CHECK_MESSAGE(e.err <= 1.0, e.str());
      }
    });
  }
}

TEST_CASE("motion_blur_feedback: blend 0 copies, the first frame is the input, 1x1 and odd sizes") {
  for (const auto& item : {std::pair{1, 1}, std::pair{37, 19}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    const std::vector<fx::Image> inputs = frames(w, h, 3, -1.0f, 2.0f);
    for (double blend : {0.0, 0.5}) {
      const double b = double(float(blend));
      const auto chain = feedbackChain(blend, true);
      CAPTURE(w);
      CAPTURE(blend);
      fx::test::sequenceEachMode(chain, inputs, [&](PassMode, const Outputs& out) {
        // Frame 0 is the input exactly (fx_history_valid is false, history cleared).
        CHECK(out[0].rgba == inputs[0].rgba);
        std::vector<double> acc(inputs[0].rgba.size());
        for (size_t f = 0; f < inputs.size(); ++f) {
          for (size_t k = 0; k < acc.size(); ++k)
            acc[k] = fx::ref::motionBlurStep(inputs[f].rgba[k], acc[k], f > 0, b);
          if (blend == 0.0) CHECK(out[f].rgba == inputs[f].rgba);
          const auto e = fx::test::relativeError(
              out[f],
              [&](int x, int y, int c) {
                return acc[(size_t(y) * size_t(w) + size_t(x)) * 4 + size_t(c)];
              },
              0.1);
          CHECK_MESSAGE(e.err <= 1e-5, e.str());
        }
      });
    }
  }
}
