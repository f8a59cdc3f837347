// See effect.json: the camera helpers at every pixel, from scene.depth.
#include "../../../effects/common/camera.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  float d = fx_fetch(depth, pixel).r;
  if (what == WHAT_DEPTH)
    return vec4(fx_linear_depth(d), fx_view_distance(uv, d), fx_is_sky(d) ? 1.0 : 0.0, 0.0);
  if (what == WHAT_VIEW) return vec4(fx_view_position(uv, d), 0.0);
  if (what == WHAT_WORLD) return vec4(fx_world_position(uv, d), 0.0);
  if (what == WHAT_RAY) return vec4(fx_view_ray(uv), 0.0);
  if (what == WHAT_EYE) return vec4(fx_camera_position(), 0.0);
  return vec4(fx_prev_uv(fx_world_position(uv, d)), 0.0, 0.0);
}
