// Full-resolution composite (Jimenez 2014): the sharp input where the CoC is under half a pixel,
// blending into the far layer by a CoC of 1.5 pixels, then the premultiplied near layer over
// that. Both layers are half resolution, read bilinearly at this pixel's place in them (exact
// for odd sizes too). Where neither layer applies the input passes through unchanged, NaN and
// Inf included; where one does, non-finite input counts as 0.
// view = coc shows the full-resolution CoC instead: r the near CoC, b the far CoC, in pixels.
#include "dof_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 sharp = fx_fetch(color, pixel);
  float coc = dof_coc(fx_fetch(depth, pixel).r, fx_resolution.y, fx_resolution.y);
  if (view == VIEW_COC) return vec4(max(-coc, 0.0), 0.0, max(coc, 0.0), 1.0);
  vec2 at = (vec2(pixel) + 0.5) / (2.0 * far_size.xy);
  vec3 rgb = sharp.rgb;
  float farWeight = smoothstep(0.5, 1.5, coc);
  if (farWeight > 0.0) rgb = mix(dof_sanitize(rgb), fx_sample(far, at).rgb, farWeight);
  vec4 front = fx_sample(near, at);
  if (front.a > 0.0) rgb = dof_sanitize(rgb) * (1.0 - front.a) + front.rgb;
  return vec4(rgb, sharp.a);
}
