// Smooth noise for the watercolour passes, built on the library's hashes
// (effects/common/noise.glsl): value noise (a hashed value at every lattice point, blended with
// the quintic fade 6t^5 - 15t^4 + 10t^3, so it is continuous with continuous first and second
// derivatives) and its fractal sum. It is a pure function of the position: a still camera sees
// still paper. tests/reference/watercolour.h computes the same values in double precision.
#ifndef WATERCOLOUR_PAPER_GLSL
#define WATERCOLOUR_PAPER_GLSL

#include "../common/noise.glsl"

// The value at lattice point i of noise `seed`, uniform in [0, 1).
float wc_lattice(ivec2 i, uint seed) { return fx_hash_to_float(fx_pcg3d(uvec3(uvec2(i), seed)).x); }

// Value noise at p in lattice units, in [0, 1).
float wc_value_noise(vec2 p, uint seed) {
  vec2 i = floor(p), f = p - i;
  vec2 t = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  ivec2 k = ivec2(i);
  float a = wc_lattice(k, seed), b = wc_lattice(k + ivec2(1, 0), seed);
  float c = wc_lattice(k + ivec2(0, 1), seed), d = wc_lattice(k + ivec2(1, 1), seed);
  return mix(mix(a, b, t.x), mix(c, d, t.x), t.y);
}

// `octaves` octaves of value noise, each of twice the frequency and half the amplitude of the
// one before and with its own seed, divided by the amplitudes' sum: in [0, 1).
float wc_fbm(vec2 p, int octaves, uint stream) {
  float sum = 0.0, amp = 1.0, norm = 0.0;
  for (int k = 0; k < octaves; ++k) {
    sum += amp * wc_value_noise(p, stream * 16u + uint(k));
    norm += amp;
    p *= 2.0;
    amp *= 0.5;
  }
  return sum / norm;
}

// The noise at a pixel's centre for a feature size of `scale` pixels, in GL pixel coordinates
// (row 0 at the bottom).
float wc_pixel_fbm(ivec2 pixel, float scale, int octaves, uint stream) {
  return wc_fbm((vec2(pixel) + 0.5) / scale, octaves, stream);
}

#endif
