// The structure tensor (E, F, G) = sum over r, g, b of (fx^2, fx fy, fy^2), from Sobel
// derivatives of the colour compressed by v / (1 + v), so HDR and 1e6 cannot overflow it
// (Kyprianidis et al. 2009, section 3). Non-finite taps count as the centre; negatives as 0.
// The anisotropic Kuwahara smooths it with gaussian_blur's shader (effect.json).
#include "../common/color.glsl"

vec3 compressed(ivec2 p, vec3 fallback) {
  vec3 c = fx_fetch(src, p).rgb, r;
  for (int k = 0; k < 3; ++k) {
    float v = max(c[k], 0.0);
    r[k] = fx_is_finite(c[k]) ? v / (1.0 + v) : fallback[k];
  }
  return r;
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec3 m = compressed(pixel, vec3(0.0));
  vec3 t[9];
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) t[(dy + 1) * 3 + dx + 1] = compressed(pixel + ivec2(dx, dy), m);
  vec3 fx = 0.25 * ((t[2] - t[0]) + 2.0 * (t[5] - t[3]) + (t[8] - t[6]));
  vec3 fy = 0.25 * ((t[6] - t[0]) + 2.0 * (t[7] - t[1]) + (t[8] - t[2]));
  return vec4(dot(fx, fx), dot(fx, fy), dot(fy, fy), 1.0);
}
