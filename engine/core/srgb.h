// The exact piecewise sRGB transfer functions of IEC 61966-2-1, in double precision. Image I/O
// uses them for PNG decoding and encoding; CPU references (tonemap) reuse them so the GPU is
// compared against one definition.
#pragma once

#include <cmath>

namespace fx {

// Encoded sRGB value -> linear light. Linear below the knee (0.04045), so negatives map to
// negatives; NaN stays NaN. The standard's rounded constants leave the pieces slightly apart:
// a step of +2.3e-9 at this knee and of -2.9e-8 at linearToSrgb's (0.0031308).
[[nodiscard]] inline double srgbToLinear(double v) {
  if (v <= 0.04045) return v / 12.92;
  return std::pow((v + 0.055) / 1.055, 2.4);
}

// Linear light -> encoded sRGB value (the OETF). Linear below 0.0031308.
[[nodiscard]] inline double linearToSrgb(double v) {
  if (v <= 0.0031308) return v * 12.92;
  return 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

}  // namespace fx
