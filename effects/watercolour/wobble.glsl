// Wobbling (Bousseau et al. 2006, section 4): the abstracted image read at an offset of up to
// `wobble` pixels in x and y, driven by two independent low-frequency noises of feature size
// wobble_scale, so straight outlines turn irregular like a hand-laid wash. The read is bilinear
// in fp32 from four fetches (effects/common/sampling.glsl), not the hardware filter, so it is
// the same on every GPU. A non-finite pixel passes through; a read that meets a non-finite texel
// keeps the pixel's own value, so a bad pixel does not spread.
#include "../common/color.glsl"
#include "../common/sampling.glsl"
#include "paper.glsl"

bool finiteRgba(vec4 c) {
  return fx_is_finite(c.r) && fx_is_finite(c.g) && fx_is_finite(c.b) && fx_is_finite(c.a);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  if (!finiteRgba(c) || wobble == 0.0) return c;
  vec2 n = vec2(wc_pixel_fbm(pixel, wobble_scale, 2, 1u), wc_pixel_fbm(pixel, wobble_scale, 2, 2u));
  vec2 at = vec2(pixel) + wobble * (2.0 * n - 1.0);  // in texel-centre units
  vec2 base = floor(at);
  vec4 r = fx_bilinear_clamp(src, ivec2(base), at - base);
  return finiteRgba(r) ? r : c;
}
