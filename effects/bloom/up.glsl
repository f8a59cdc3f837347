#include "bloom_common.glsl"

// 3x3 tent upsample, (1 2 1; 2 4 2; 1 2 1) / 16 of bilinear reads one coarse texel apart. Fine
// pixel p sits at coarse coordinate (p - 0.5) / 2, the inverse of the downsample's 2q + 0.5, so
// the bilinear fraction is 0.75 (p even) or 0.25 (p odd) and, per axis, the tent folds into 4
// weights over coarse texels i0 - 1 .. i0 + 2, i0 = floor((p - 1) / 2): (1 5 7 3) / 16 for even
// p, (3 7 5 1) / 16 for odd p. Reads past the border clamp to edge.

// quality exact: the 4x4 weights as texel math, 16 texelFetches, exact on every GPU.
vec4 tentWeights(int p) { return (p & 1) == 0 ? vec4(1, 5, 7, 3) / 16.0 : vec4(3, 7, 5, 1) / 16.0; }

vec4 tentExact(ivec2 pixel) {
  ivec2 i0 = (pixel - 1) >> 1;  // floor((p - 1) / 2), also for p = 0
  vec4 wx = tentWeights(pixel.x), wy = tentWeights(pixel.y);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 4; ++y) {
    vec4 row = vec4(0.0);
    for (int x = 0; x < 4; ++x) row += wx[x] * fx_fetch(coarse, i0 + ivec2(x - 1, y - 1));
    sum += wy[y] * row;
  }
  return sum;
}

// quality fast: the tent is separable, so each axis's 4 weights w0..w3 are 2 bilinear taps, one
// over texels (i0 - 1, i0) with weight w0 + w1 at fraction w1 / (w0 + w1), one over
// (i0 + 1, i0 + 2) with weight w2 + w3 at fraction w3 / (w2 + w3), and the 4x4 block is 2x2 = 4
// taps. With k = p >> 1 and texel j's centre at j + 0.5, the taps sit at coarse texel
// coordinates (even p) k - 2/3 and k + 0.8, weights 6/16 and 10/16, fractions 5/6 and 3/10;
// (odd p) k + 0.2 and k + 5/3, weights 10/16 and 6/16, fractions 7/10 and 1/6. Both weighted
// means land on the tent's centre, (p + 0.5) / 2. Clamp-to-edge clamps each texel of a tap as
// fx_fetch does, so borders and odd sizes match the exact path.
void tentAxis(int p, out vec2 pos, out vec2 w) {
  float k = float(p >> 1);
  if ((p & 1) == 0) {
    pos = vec2(k - 2.0 / 3.0, k + 0.8);
    w = vec2(0.375, 0.625);
  } else {
    pos = vec2(k + 0.2, k + 5.0 / 3.0);
    w = vec2(0.625, 0.375);
  }
}

vec4 tentFast(ivec2 pixel) {
  vec2 px, wx, py, wy;
  tentAxis(pixel.x, px, wx);
  tentAxis(pixel.y, py, wy);
  px *= coarse_size.z;
  py *= coarse_size.w;
  return wy.x * (wx.x * fx_sample(coarse, vec2(px.x, py.x)) + wx.y * fx_sample(coarse, vec2(px.y, py.x))) +
         wy.y * (wx.x * fx_sample(coarse, vec2(px.x, py.y)) + wx.y * fx_sample(coarse, vec2(px.y, py.y)));
}

// quality dual_kawase: Bjorge's 8-tap upsample. Fine pixel p sits at coarse coordinate
// (p + 0.5) / 2 (the coarse level's own texel units, so odd fine sizes map as the downsample
// did); four taps one coarse texel away along the axes weigh 1, four at the half-texel
// diagonals weigh 2, sum / 12. The fractions are multiples of 1/4, on every filter's grid.
vec4 dualKawaseUp(ivec2 pixel) {
  const vec2 offsets[8] = vec2[8](vec2(-1, 0), vec2(1, 0), vec2(0, -1), vec2(0, 1), vec2(-0.5, -0.5),
                                  vec2(0.5, -0.5), vec2(-0.5, 0.5), vec2(0.5, 0.5));
  vec2 c = (vec2(pixel) + 0.5) * 0.5;
  vec4 sum = vec4(0.0);
  for (int k = 0; k < 8; ++k)
    sum += (k < 4 ? 1.0 : 2.0) * fx_sample(coarse, (c + offsets[k]) * coarse_size.zw);
  return sum / 12.0;
}

vec4 effect(vec2 uv, ivec2 pixel) {
  // box reads the tent as texel math, like exact.
  vec4 sum = quality == QUALITY_FAST          ? tentFast(pixel)
             : quality == QUALITY_DUAL_KAWASE ? dualKawaseUp(pixel)
                                              : tentExact(pixel);
  // Every level but the full-resolution one adds its own downsample: up[i] = down[N-2-i] +
  // tent(up[i-1]). The last instance only upsamples (its `fine` is the threshold image).
  if (fx_iteration < fx_iterations - 1) sum += fx_fetch(fine, pixel);
  return min(sum, vec4(kBloomMax));
}
