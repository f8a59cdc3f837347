// Noise for effects: integer hashes, their conversion to floats in [0, 1), interleaved gradient
// noise and per-frame seeds from fx_frame. Everything is a pure function of its arguments (and
// of fx_frame for the *_frame helpers), so a frame renders the same twice and every pixel of
// every frame gets its own values. tests/reference/noise.h computes the same bits on the CPU;
// docs/effect-format.md#noise lists the helpers.
#ifndef FX_COMMON_NOISE_GLSL
#define FX_COMMON_NOISE_GLSL

// The hashes below are from Jarzynski and Olano, "Hash Functions for GPU Rendering", Journal of
// Computer Graphics Techniques 9(3), 2020, which ranks them by quality and speed: `pcg` is PCG's
// LCG step followed by its RXS-M-XS output permutation (O'Neill 2014), one 32-bit value to one;
// `pcg3d` and `pcg4d` are their multi-dimensional variants (an LCG step per lane, two rounds of
// lanes multiplied into each other around an xorshift), N values to N. GLSL's uint arithmetic
// wraps modulo 2^32, which these rely on.
uint fx_pcg(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

uvec3 fx_pcg3d(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v;
}

uvec4 fx_pcg4d(uvec4 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  v ^= v >> 16u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  return v;
}

// A hash to a float in [0, 1): its top 24 bits times 2^-24. Every result is exact in fp32 (24
// bits of mantissa), the 2^24 values are equally likely, and 1 is never reached, which a plain
// float(h) / 4294967295.0 would round up to.
float fx_hash_to_float(uint h) { return float(h >> 8u) * (1.0 / 16777216.0); }
vec2 fx_hash_to_float(uvec2 h) { return vec2(h >> 8u) * (1.0 / 16777216.0); }
vec3 fx_hash_to_float(uvec3 h) { return vec3(h >> 8u) * (1.0 / 16777216.0); }
vec4 fx_hash_to_float(uvec4 h) { return vec4(h >> 8u) * (1.0 / 16777216.0); }

// White noise: four independent uniforms in [0, 1) for a pixel, a frame and a stream. Use a
// different `stream` for every independent use within one effect (grain and dither, say), so
// they do not correlate. The pixel is taken as unsigned: negative coordinates wrap, and are as
// good as any other.
vec4 fx_white_noise(ivec2 pixel, int frame, uint stream) {
  return fx_hash_to_float(fx_pcg4d(uvec4(uvec2(pixel), uint(frame), stream)));
}

// The same for the current frame (fx_frame): new values every frame, the same values whenever
// the same frame is rendered again.
vec4 fx_white_noise_frame(ivec2 pixel, uint stream) {
  return fx_white_noise(pixel, fx_frame, stream);
}

// A 32-bit seed for the current frame, for effects that hash their own coordinates: different
// for every frame (fx_pcg is a bijection of the 32-bit integers, so no two frames of the first
// 2^32 share one) and equal whenever the same frame is rendered again.
uint fx_frame_seed() { return fx_pcg(uint(fx_frame)); }

// Interleaved gradient noise (Jorge Jimenez, "Next Generation Post Processing in Call of Duty:
// Advanced Warfare", SIGGRAPH 2014 course Advances in Real-Time Rendering): a value in [0, 1)
// per pixel whose neighbours in any 3x3 block take well-spread values, so that a dither or a
// rotation driven by it averages out over a few pixels. `p` is the pixel's integer coordinate
// (vec2(pixel)). It is computed in fp32, so values from coordinates above a few thousand carry
// an error of about 1e-3 (the inner fract loses bits); it is meant for dithering, not for
// statistics.
float fx_ign(vec2 p) { return fract(52.9829189 * fract(dot(p, vec2(0.06711056, 0.00583715)))); }

// Interleaved gradient noise that changes every frame: the pixel is shifted by 5.588238 pixels
// per frame along the diagonal, over a cycle of 64 frames (the animation described by Alan
// Wolfe, "Interleaved Gradient Noise: A Different Kind of Low Discrepancy Sequence", 2022, after
// Jimenez), so that a temporal filter sees a well-spread sequence at every pixel.
float fx_ign_frame(ivec2 pixel, int frame) {
  return fx_ign(vec2(pixel) + 5.588238 * float(frame & 63));
}

#endif
