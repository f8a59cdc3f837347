#include "bloom_common.glsl"

// The 13-tap downsample of Jimenez, "Next Generation Post Processing in Call of Duty: Advanced
// Warfare" (SIGGRAPH 2014). Output texel q covers the 2x2 block at 2q of the finer level, so
// every one of the 13 taps lands exactly between four texels and is the mean of a 2x2 block.
// Odd sizes drop the last row/column (like GL mipmaps); reads past the border clamp to edge.

// quality exact: the mean as texel math, 4 texelFetches per tap (52 per texel), exact and
// identical on every GPU.
vec4 boxExact(ivec2 p) {
  return 0.25 * (fx_fetch(src, p) + fx_fetch(src, p + ivec2(1, 0)) + fx_fetch(src, p + ivec2(0, 1)) +
                 fx_fetch(src, p + ivec2(1, 1)));
}

// quality fast: one bilinear tap at the corner the four texels share, texel coordinate p + 1 of
// the input's own size (not the output's uv, which misses the corner when the input is odd).
// The weights there are 1/2 per axis, on the grid of every filter (8 fractional bits on NVIDIA),
// and clamp-to-edge repeats the border texel just as fx_fetch does.
vec4 boxFast(ivec2 p) { return fx_sample(src, vec2(p + 1) * src_size.zw); }

// The block offsets from 2q of the 13 taps: a 3x3 grid two texels apart, then 4 inner ones.
const ivec2 kTaps[13] = ivec2[13](ivec2(-2, -2), ivec2(0, -2), ivec2(2, -2), ivec2(-2, 0),
                                  ivec2(0, 0), ivec2(2, 0), ivec2(-2, 2), ivec2(0, 2), ivec2(2, 2),
                                  ivec2(-1, -1), ivec2(1, -1), ivec2(-1, 1), ivec2(1, 1));

// quality dual_kawase: the 5-tap downsample of Bjorge, "Bandwidth-Efficient Rendering"
// (SIGGRAPH 2015): a tap of weight 4 at the corner 2q + 1 the output texel's 2x2 block shares and
// four of weight 1 at the diagonal corners one input texel away (half an output texel, the
// "half pixel"), sum / 8. Every tap sits on a corner, a 2x2 mean at weights 1/2. On the first step
// each tap weighs 1 / (1 + luma) as well, the Karis average applied per tap.
vec4 dualKawaseDown(ivec2 q) {
  const vec2 offsets[5] = vec2[5](vec2(0), vec2(-1, -1), vec2(1, -1), vec2(-1, 1), vec2(1, 1));
  vec2 c = vec2(2 * q + 1);
  vec4 sum = vec4(0.0);
  float wsum = 0.0;
  for (int k = 0; k < 5; ++k) {
    vec4 t = fx_sample(src, (c + offsets[k]) * src_size.zw);
    float w = k == 0 ? 4.0 : 1.0;
    if (fx_iteration == 0) w /= 1.0 + bloom_luma(t.rgb);
    sum += w * t;
    wsum += w;
  }
  return sum / wsum;
}

vec4 effect(vec2 uv, ivec2 pixel) {
  if (quality == QUALITY_DUAL_KAWASE) return dualKawaseDown(pixel);
  // quality box: the plain 2x2 mean of the block, as texel math; no Karis average (one tap).
  if (quality == QUALITY_BOX) return boxExact(2 * pixel);
  ivec2 c = 2 * pixel;
  vec4 t[13];
  if (quality == QUALITY_FAST)
    for (int k = 0; k < 13; ++k) t[k] = boxFast(c + kTaps[k]);
  else
    for (int k = 0; k < 13; ++k) t[k] = boxExact(c + kTaps[k]);
  // Five overlapping 4x4 groups: the centre one weighs 0.5, the four corner ones 0.125 each.
  vec4 groups[5] = vec4[5](0.25 * (t[9] + t[10] + t[11] + t[12]), 0.25 * (t[0] + t[1] + t[3] + t[4]),
                           0.25 * (t[1] + t[2] + t[4] + t[5]), 0.25 * (t[3] + t[4] + t[6] + t[7]),
                           0.25 * (t[4] + t[5] + t[7] + t[8]));
  float weights[5] = float[5](0.5, 0.125, 0.125, 0.125, 0.125);
  // Karis average on the first step only (Karis, "Real Shading in Unreal Engine 4", 2013, as
  // Jimenez applies it per group): weighting each group by 1 / (1 + luma) stops a single very
  // bright pixel (a firefly) from flickering as a big blob in the coarse levels.
  if (fx_iteration == 0)
    for (int g = 0; g < 5; ++g) weights[g] /= 1.0 + bloom_luma(groups[g].rgb);
  vec4 sum = vec4(0.0);
  float wsum = 0.0;
  for (int g = 0; g < 5; ++g) {
    sum += weights[g] * groups[g];
    wsum += weights[g];
  }
  return sum / wsum;
}
