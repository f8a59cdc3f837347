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

// Gradient noise (Ken Perlin, "Improving Noise", SIGGRAPH 2002): at every integer lattice point a
// pseudo-random gradient, here chosen by fx_pcg3d of the point from Perlin's 16 directions (the
// 12 edges of a cube, four of them twice); between them the quintic fade 6t^5 - 15t^4 + 10t^3,
// so the noise and its first two derivatives are continuous. 0 at every lattice point, about
// [-1, 1] elsewhere, smooth on the scale of one lattice cell: for patterns that move (caustics,
// ripples), with the third coordinate as time. tests/reference/gradient_noise.h is its twin.
float fx_gradient_dot_(ivec3 cell, vec3 f) {
  uint h = fx_pcg3d(uvec3(cell)).x & 15u;
  float u = h < 8u ? f.x : f.y;
  float v = h < 4u ? f.y : (h == 12u || h == 14u ? f.x : f.z);
  return ((h & 1u) == 0u ? u : -u) + ((h & 2u) == 0u ? v : -v);
}

float fx_gradient_noise(vec3 p) {
  vec3 i = floor(p);
  vec3 f = p - i;
  ivec3 c = ivec3(i);
  vec3 w = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  float n000 = fx_gradient_dot_(c, f);
  float n100 = fx_gradient_dot_(c + ivec3(1, 0, 0), f - vec3(1, 0, 0));
  float n010 = fx_gradient_dot_(c + ivec3(0, 1, 0), f - vec3(0, 1, 0));
  float n110 = fx_gradient_dot_(c + ivec3(1, 1, 0), f - vec3(1, 1, 0));
  float n001 = fx_gradient_dot_(c + ivec3(0, 0, 1), f - vec3(0, 0, 1));
  float n101 = fx_gradient_dot_(c + ivec3(1, 0, 1), f - vec3(1, 0, 1));
  float n011 = fx_gradient_dot_(c + ivec3(0, 1, 1), f - vec3(0, 1, 1));
  float n111 = fx_gradient_dot_(c + ivec3(1, 1, 1), f - vec3(1, 1, 1));
  float x00 = mix(n000, n100, w.x), x10 = mix(n010, n110, w.x);
  float x01 = mix(n001, n101, w.x), x11 = mix(n011, n111, w.x);
  return mix(mix(x00, x10, w.y), mix(x01, x11, w.y), w.z);
}

#endif

// Blue noise: effects/common/blue_noise.png, a tileable 64x64 texture of four independent
// blue-noise channels made by tools/make-blue-noise.py (void and cluster, Ulichney 1993).
// Neighbouring values differ as much as possible, so a dither or a sample pattern driven by it
// averages out over a few pixels with no clumps and no low-frequency blotches. The texture is an
// input of the pass, so the effect declares it (docs/effect-format.md#blue-noise) and names its
// sampler before including this file:
//     #define FX_BLUE_NOISE blue_noise
//     #include "../common/noise.glsl"
// This block has its own guard, outside the file's, so the #define may come before any include
// of noise.glsl that has it in effect.
#if defined(FX_BLUE_NOISE) && !defined(FX_COMMON_BLUE_NOISE_GLSL)
#define FX_COMMON_BLUE_NOISE_GLSL

// The four channels at `pixel` (repeating every 64 pixels), each uniform on (0, 1): the file's
// bytes k give (k + 0.5) / 256. Engines may store the 8-bit file at another precision (this one
// uploads it as rgba16f, which does not hold k / 255 exactly), so k is recovered by rounding.
vec4 fx_blue_noise(ivec2 pixel) {
  vec4 t = texelFetch(FX_BLUE_NOISE, pixel & 63, 0);
  return (floor(t * 255.0 + 0.5) + 0.5) / 256.0;
}

// The texture's shift in frame `frame`: the R2 sequence (Martin Roberts, "The Unreasonable
// Effectiveness of Quasirandom Sequences", 2018), frame * (1 / g, 1 / g^2) modulo 1 with g the
// plastic number 1.3247..., times 64. It is computed in 32-bit fixed point (the two constants are
// 2^32 / g and 2^32 / g^2, rounded; uint arithmetic wraps modulo 2^32, which is the modulo 1),
// so it is exact on every GPU and for every frame. Successive shifts are well spread over the
// 64 x 64 tile, so each pixel sees a low-discrepancy sequence over time.
ivec2 fx_blue_noise_shift(int frame) {
  return ivec2((uint(frame) * uvec2(3242174889u, 2447445414u)) >> 26u);
}

// Blue noise that changes every frame (fx_frame): spatially blue in every frame, and each
// pixel's values over frames well spread, for temporal accumulation.
vec4 fx_blue_noise_frame(ivec2 pixel) { return fx_blue_noise(pixel + fx_blue_noise_shift(fx_frame)); }

#endif
