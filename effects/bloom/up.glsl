#include "bloom_common.glsl"

// 3x3 tent upsample, (1 2 1; 2 4 2; 1 2 1) / 16 of bilinear reads one coarse texel apart, done
// as exact texel math. Fine pixel p sits at coarse coordinate (p - 0.5) / 2, the inverse of the
// downsample's 2q + 0.5, so the bilinear fraction is 0.75 (p even) or 0.25 (p odd) and the tent
// folds into 4 integer weights per axis over coarse texels i0 - 1 .. i0 + 2.
vec4 tentWeights(int p) { return (p & 1) == 0 ? vec4(1, 5, 7, 3) / 16.0 : vec4(3, 7, 5, 1) / 16.0; }

vec4 effect(vec2 uv, ivec2 pixel) {
  ivec2 i0 = (pixel - 1) >> 1;  // floor((p - 1) / 2), also for p = 0
  vec4 wx = tentWeights(pixel.x), wy = tentWeights(pixel.y);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 4; ++y) {
    vec4 row = vec4(0.0);
    for (int x = 0; x < 4; ++x) row += wx[x] * fx_fetch(coarse, i0 + ivec2(x - 1, y - 1));
    sum += wy[y] * row;
  }
  // Every level but the full-resolution one adds its own downsample: up[i] = down[N-2-i] +
  // tent(up[i-1]). The last instance only upsamples (its `fine` is the threshold image).
  if (fx_iteration < fx_iterations - 1) sum += fx_fetch(fine, pixel);
  return min(sum, vec4(kBloomMax));
}
