// Neon composite: the image scaled by `background`, plus the lines (lines.glsl), plus `glow`
// times the lines blurred by gaussian_blur's two passes (glow_sum). Alpha is the image's; a
// non-finite pixel passes through (lines.glsl gave it no line, so it glows nowhere).
#include "../common/color.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  if (!fx_is_finite(c.r) || !fx_is_finite(c.g) || !fx_is_finite(c.b)) return c;
  vec3 l = fx_fetch(lines, pixel).rgb, g = fx_fetch(glow_sum, pixel).rgb;
  return vec4(c.rgb * background + l + glow * g, c.a);
}
