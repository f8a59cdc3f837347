// Double-precision reference of effects/motion_blur_feedback: one step of the recurrence, and the
// round-toward-zero fp16 store of the GPU (docs/gl-notes.md, "fp16 stores round toward zero") for
// the rgba16f accumulator.
#pragma once

#include <cmath>

#include "tests/reference/color.h"

namespace fx::ref {

// acc_0 = clean(x_0), acc_n = mix(clean(x_n), acc_(n-1), blend); a non-finite channel of x
// takes the previous accumulated value (0 on the first frame), finite ones clamp to +-65504.
inline double motionBlurStep(double x, double prev, bool historyValid, double blend) {
  if (!historyValid) prev = 0.0;
  const double clean = sanitize(x, prev);
  return historyValid ? clean + (prev - clean) * blend : clean;
}

// `v` (finite, |v| <= 65504) rounded toward zero to the nearest fp16 value.
inline double halfRoundTowardZero(double v) {
  const double a = std::abs(v);
  if (a == 0.0) return 0.0;
  int e = 0;
  std::frexp(a, &e);                                          // a = m * 2^e, m in [0.5, 1)
  const double ulp = std::ldexp(1.0, std::max(e - 11, -24));  // 10 mantissa bits; subnormals
  return std::copysign(std::floor(a / ulp) * ulp, v);
}

// One fp16 ulp at |v|: the error bound of a single store.
inline double halfUlp(double v) {
  int e = 0;
  std::frexp(std::max(std::abs(v), 1e-30), &e);
  return std::ldexp(1.0, std::max(e - 11, -24));
}

}  // namespace fx::ref
