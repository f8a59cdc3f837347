// Reference of effects/common/noise.glsl: the same integer hashes (exact, uint32_t wraps like
// GLSL's uint), the same hash-to-float, and interleaved gradient noise in fp32 as the GPU
// computes it.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace fx::ref {

using U3 = std::array<uint32_t, 3>;
using U4 = std::array<uint32_t, 4>;

// Jarzynski and Olano 2020, "Hash Functions for GPU Rendering" (JCGT 9(3)): pcg, pcg3d, pcg4d.
inline uint32_t pcg(uint32_t v) {
  const uint32_t state = v * 747796405u + 2891336453u;
  const uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

inline U3 pcg3d(U3 v) {
  for (uint32_t& x : v) x = x * 1664525u + 1013904223u;
  for (int round = 0; round < 2; ++round) {
    v[0] += v[1] * v[2];
    v[1] += v[2] * v[0];
    v[2] += v[0] * v[1];
    if (round == 0)
      for (uint32_t& x : v) x ^= x >> 16u;
  }
  return v;
}

inline U4 pcg4d(U4 v) {
  for (uint32_t& x : v) x = x * 1664525u + 1013904223u;
  for (int round = 0; round < 2; ++round) {
    v[0] += v[1] * v[3];
    v[1] += v[2] * v[0];
    v[2] += v[0] * v[1];
    v[3] += v[1] * v[2];
    if (round == 0)
      for (uint32_t& x : v) x ^= x >> 16u;
  }
  return v;
}

// fx_hash_to_float: the top 24 bits times 2^-24, exact in float and in double.
inline double hashToFloat(uint32_t h) { return double(h >> 8u) / 16777216.0; }

// fx_white_noise(pixel, frame, stream).
inline std::array<double, 4> whiteNoise(int x, int y, int frame, uint32_t stream) {
  const U4 h = pcg4d({uint32_t(x), uint32_t(y), uint32_t(frame), stream});
  return {hashToFloat(h[0]), hashToFloat(h[1]), hashToFloat(h[2]), hashToFloat(h[3])};
}

inline uint32_t frameSeed(int frame) { return pcg(uint32_t(frame)); }

// fx_ign in fp32, operation by operation as written in GLSL (a GPU may fuse the dot product's
// multiply-add, so compare with a tolerance of a few ulps of the inner product times 53).
inline float ign(float px, float py) {
  const float d = px * 0.06711056f + py * 0.00583715f;
  const float inner = d - std::floor(d);
  const float outer = 52.9829189f * inner;
  return outer - std::floor(outer);
}

inline float ignFrame(int x, int y, int frame) {
  const float shift = 5.588238f * float(frame & 63);
  return ign(float(x) + shift, float(y) + shift);
}

// The distance between two values on the circle [0, 1): IGN's fract may wrap 0.99999 to 0.
inline double circularDistance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

}  // namespace fx::ref
