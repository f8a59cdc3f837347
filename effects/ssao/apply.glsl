// The vertical axis of the denoise, then the visibility raised to `strength` multiplies the
// colour (or is the output, for view = ao). A non-finite colour passes through unchanged.
#include "../common/color.glsl"
#include "denoise.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  float vis = ssao_denoise(ao, pixel, ivec2(0, 1)).x;
  float a = strength == 0.0 ? 1.0 : pow(clamp(vis, 0.0, 1.0), strength);
  if (view == VIEW_AO) return vec4(vec3(a), 1.0);
  vec4 c = fx_fetch(color, pixel);
  if (!fx_is_finite(c.r) || !fx_is_finite(c.g) || !fx_is_finite(c.b)) return c;
  return vec4(c.rgb * a, c.a);
}
