// Neon lines: the edge strength e (edge's own edge.glsl, run by effect.json with the line colour
// defined as white over no image, so its output is e) times an HSL colour and the intensity.
// The glow passes blur this; neon.glsl adds both over the image.
#include "../common/color.glsl"

bool finiteRgb(vec3 c) { return fx_is_finite(c.r) && fx_is_finite(c.g) && fx_is_finite(c.b); }

// The parameter hue at this pixel: `hue` at time 0 in the bottom-left corner, turning by
// hue_speed degrees a second and by hue_spread degrees along the diagonal to the top-right corner.
float paramHue(vec2 uv) { return fx_wrap_hue(hue + hue_speed * fx_time + hue_spread * 0.5 * (uv.x + uv.y)); }

// The image's hue, boosted: HSL (image hue, saturation, lightness). Hue is undefined at zero
// saturation and ill-conditioned near it (a change of one ulp of grey turns it anywhere), so the
// colour fades into the parameter hue's as the HSV saturation (max - min) / max falls below
// grey_saturation. The fade is of colours, not of hues, and its weight shrinks as fast as the
// hue's rounding error grows, so the result is continuous and well-conditioned everywhere.
// Negative channels count as 0; hue and HSV saturation do not depend on the scale, so HDR and
// 1e6 are as good as [0, 1].
vec3 imageColour(vec3 c, vec3 fallback) {
  vec3 v = max(c, vec3(0.0));
  float hi = max(v.r, max(v.g, v.b)), lo = min(v.r, min(v.g, v.b));
  float s = hi > 0.0 ? (hi - lo) / hi : 0.0;
  float w = clamp(s / grey_saturation, 0.0, 1.0);
  if (w == 0.0) return fallback;
  vec3 own = fx_hsl_to_rgb(vec3(fx_rgb_to_hsl(v / hi).x, saturation, lightness));
  return mix(fallback, own, w);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec3 c = fx_fetch(src, pixel).rgb;
  if (!finiteRgb(c)) return vec4(0.0);  // no line, and nothing for the glow to spread
  float e = clamp(fx_fetch(edge, pixel).r, 0.0, 1.0);
  vec3 colour = fx_hsl_to_rgb(vec3(paramHue(uv), saturation, lightness));
  if (hue_source == HUE_SOURCE_IMAGE) colour = imageColour(c, colour);
  return vec4(e * intensity * colour, 1.0);
}
