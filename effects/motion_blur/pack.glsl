// The blur half-vector and the linear depth of every pixel, in one texture for the gather:
// (h.x, h.y, z, 0) with h = velocity * shutter / 2 in pixels (+y up), clamped to max_blur pixels
// and 0 where the velocity is not finite, and z the linear view depth (finite, in [0, fx_far]).
#include "../common/color.glsl"
#include "motion_blur_common.glsl"

// The view distance of window depth d for GL's perspective projection with fx_near and fx_far
// (docs/shading.md, scene.depth): z = 2nf / (f + n - ndc (f - n)), ndc = 2d - 1. The sky and NaN
// give fx_far, and the result is clamped to [0, fx_far]. This is fx_linear_depth of the camera
// helpers (effects/common/camera.glsl, not on main when this effect was merged) for perspective
// cameras; switching to it (and to orthographic cameras) is the include and this one call.
float mb_linear_depth(float d) {
  if (!(d < 1.0)) return fx_far;
  float ndc = 2.0 * max(d, 0.0) - 1.0;
  float z = 2.0 * fx_near * fx_far / (fx_far + fx_near - ndc * (fx_far - fx_near));
  return z < fx_far ? max(z, 0.0) : fx_far;
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec2 v = fx_fetch(velocity, pixel).xy;
  if (!fx_is_finite(v.x) || !fx_is_finite(v.y)) v = vec2(0.0);
  // The components are bounded first so that the length below cannot overflow.
  vec2 h = clamp(v, vec2(-1e6), vec2(1e6)) * (0.5 * shutter);
  float len = length(h);
  float k = float(max_blur);
  if (len > k) h *= k / len;
  float z = mb_linear_depth(fx_fetch(depth, pixel).r);
  return vec4(h, z, 0.0);
}
