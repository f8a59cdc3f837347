// One axis (SSAO_DIR) of the depth-aware denoise: a Gaussian of sigma (denoise + 1) / 2 pixels
// over `denoise` pixels each way, each tap weighted down by its depth's difference from the
// centre's relative to the centre's depth, so that occlusion does not leak across depth edges.
// Reads and writes (visibility, linear depth).
#include "ssao_common.glsl"

// The depth weight: 1 for the same depth, falling as a Gaussian of the relative difference,
// with 1/e at 4% of the centre's depth (a plane tilted 60 degrees changes depth by about that
// over 4 pixels at 1080p).
float ssao_depth_weight(float zc, float zi) {
  float r = (zi - zc) / (0.04 * max(zc, 1e-4));
  return exp(-r * r);
}

vec2 ssao_denoise(sampler2D src, ivec2 pixel, ivec2 dir) {
  vec2 c = fx_fetch(src, pixel).rg;
  if (denoise == 0) return c;
  float sigma = 0.5 * float(denoise + 1);
  float sum = c.x, wsum = 1.0;
  for (int k = 1; k <= denoise; ++k) {
    float g = exp(-float(k * k) / (2.0 * sigma * sigma));
    for (int side = -1; side <= 1; side += 2) {
      vec2 t = fx_fetch(src, pixel + side * k * dir).rg;
      float w = g * ssao_depth_weight(c.y, t.y);
      sum += w * t.x;
      wsum += w;
    }
  }
  return vec2(sum / wsum, c.y);
}

#ifdef SSAO_DIR
vec4 effect(vec2 uv, ivec2 pixel) { return vec4(ssao_denoise(ao, pixel, SSAO_DIR), 0.0, 0.0); }
#endif
