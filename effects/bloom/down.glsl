#include "bloom_common.glsl"

// The 13-tap downsample of Jimenez, "Next Generation Post Processing in Call of Duty: Advanced
// Warfare" (SIGGRAPH 2014). Output texel q covers the 2x2 block at 2q of the finer level, so
// every one of the 13 bilinear taps lands exactly between four texels and is the mean of a 2x2
// block: done here with texelFetch, exact and identical on every GPU. Odd sizes drop the last
// row/column (like GL mipmaps); reads past the border clamp.
vec4 box(ivec2 p) {
  return 0.25 * (fx_fetch(src, p) + fx_fetch(src, p + ivec2(1, 0)) + fx_fetch(src, p + ivec2(0, 1)) +
                 fx_fetch(src, p + ivec2(1, 1)));
}

vec4 effect(vec2 uv, ivec2 pixel) {
  ivec2 c = 2 * pixel;
  vec4 a = box(c + ivec2(-2, -2)), b = box(c + ivec2(0, -2)), d = box(c + ivec2(2, -2));
  vec4 e = box(c + ivec2(-2, 0)), f = box(c), g = box(c + ivec2(2, 0));
  vec4 h = box(c + ivec2(-2, 2)), i = box(c + ivec2(0, 2)), j = box(c + ivec2(2, 2));
  vec4 k = box(c + ivec2(-1, -1)), l = box(c + ivec2(1, -1));
  vec4 m = box(c + ivec2(-1, 1)), n = box(c + ivec2(1, 1));
  // Five overlapping 4x4 groups: the centre one weighs 0.5, the four corner ones 0.125 each.
  vec4 groups[5] = vec4[5](0.25 * (k + l + m + n), 0.25 * (a + b + e + f), 0.25 * (b + d + f + g),
                           0.25 * (e + f + h + i), 0.25 * (f + g + i + j));
  float weights[5] = float[5](0.5, 0.125, 0.125, 0.125, 0.125);
  // Karis average on the first step only (Karis, "Real Shading in Unreal Engine 4", 2013, as
  // Jimenez applies it per group): weighting each group by 1 / (1 + luma) stops a single very
  // bright pixel (a firefly) from flickering as a big blob in the coarse levels.
  if (fx_iteration == 0)
    for (int t = 0; t < 5; ++t) weights[t] /= 1.0 + bloom_luma(groups[t].rgb);
  vec4 sum = vec4(0.0);
  float wsum = 0.0;
  for (int t = 0; t < 5; ++t) {
    sum += weights[t] * groups[t];
    wsum += weights[t];
  }
  return sum / wsum;
}
