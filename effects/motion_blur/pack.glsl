// The blur half-vector and the linear depth of every pixel, in one texture for the gather:
// (h.x, h.y, z, 0) with h = velocity * shutter / 2 in pixels (+y up), clamped to max_blur pixels
// and 0 where the velocity is not finite, and z the linear view depth (finite, in [0, fx_far]):
// fx_linear_depth of the camera helpers, for perspective and orthographic cameras.
#include "../common/camera.glsl"
#include "../common/color.glsl"
#include "motion_blur_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  vec2 v = fx_fetch(velocity, pixel).xy;
  if (!fx_is_finite(v.x) || !fx_is_finite(v.y)) v = vec2(0.0);
  // The components are bounded first so that the length below cannot overflow.
  vec2 h = clamp(v, vec2(-1e6), vec2(1e6)) * (0.5 * shutter);
  float len = length(h);
  float k = float(max_blur);
  if (len > k) h *= k / len;
  float z = fx_linear_depth(fx_fetch(depth, pixel).r);
  return vec4(h, z, 0.0);
}
