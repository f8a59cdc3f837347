// Pigment density (Bousseau et al. 2006, section 3): every effect of the medium is a density d
// per pixel, 1 leaving the colour alone, and the colour follows their model of a pigment layer's
// transmittance, C' = C - (C - C^2)(d - 1) = C (1 - (1 - C)(d - 1)): above 1 darker, below 1
// lighter, white paper unchanged and C in [0, 1] staying there for d in [0, 2]. Here (1 - C) is
// taken of C clamped to [0, 1], so HDR values and 1e6 are left alone instead of growing
// quadratically, and negatives scale by 2 - d. The density sums:
// - edge darkening: pigment pools at a wash's edge, so d grows with the colour gradient (the
//   RMS over r, g, b of the normalised Sobel gradient of the colour clamped to [0, 1]: a step
//   of h reads h);
// - granulation (pigment dispersion), turbulent flow and the paper's relief: noise in [0, 1)
//   at 1.5 pixels, flow_scale and paper_scale, each moving d by up to its amount either way.
// d is clamped to [0, 2]. Alpha is kept; a non-finite pixel passes through, and non-finite
// neighbours count as the centre.
#include "../common/color.glsl"
#include "paper.glsl"

bool finiteRgb(vec3 c) { return fx_is_finite(c.r) && fx_is_finite(c.g) && fx_is_finite(c.b); }

float colourGradient(ivec2 pixel, vec3 centre) {
  vec3 t[9];
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      vec3 v = fx_fetch(src, pixel + ivec2(dx, dy)).rgb;
      t[(dy + 1) * 3 + dx + 1] = finiteRgb(v) ? clamp(v, 0.0, 1.0) : centre;
    }
  vec3 gx = 0.25 * ((t[2] - t[0]) + 2.0 * (t[5] - t[3]) + (t[8] - t[6]));
  vec3 gy = 0.25 * ((t[6] - t[0]) + 2.0 * (t[7] - t[1]) + (t[8] - t[2]));
  return sqrt((dot(gx, gx) + dot(gy, gy)) / 3.0);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  if (!finiteRgb(c.rgb)) return c;
  vec3 x = clamp(c.rgb, 0.0, 1.0);
  float d = 1.0 + edge_darkening * colourGradient(pixel, x);
  d += granulation * (2.0 * wc_pixel_fbm(pixel, 1.5, 1, 3u) - 1.0);
  d += flow * (2.0 * wc_pixel_fbm(pixel, flow_scale, 3, 4u) - 1.0);
  d += paper * (2.0 * wc_pixel_fbm(pixel, paper_scale, 2, 5u) - 1.0);
  d = clamp(d, 0.0, 2.0);
  return vec4(c.rgb * (1.0 - (1.0 - x) * (d - 1.0)), c.a);
}
