// Camera helpers for effects that read scene.depth: linear view depth, view-space and world-space
// positions, the eye and the view ray, and last frame's screen position of a world point. They
// read the built-ins fx_view, fx_proj, fx_inv_view, fx_inv_proj, fx_prev_view_proj and fx_far,
// which the executor sets from the camera the scene was rendered with. `uv` is a position in
// [0, 1] of the target (the `uv` of effect()), `d` the window depth scene.depth holds, in
// [0, 1] with 1 where nothing was drawn. tests/reference/camera.h is the CPU twin;
// docs/effect-format.md#camera lists the helpers.
#ifndef FX_COMMON_CAMERA_GLSL
#define FX_COMMON_CAMERA_GLSL

// Sky: nothing was drawn at this pixel (or the depth is not a number, which is treated the same
// so that every helper below stays finite).
bool fx_is_sky(float d) { return !(d < 1.0); }

// The distance along the view axis (-z in view space) of window depth d, in scene units. GL's
// projection maps view z to ndc z = (P22 z + P32) / (P23 z + P33) (P[column][row] as fx_proj
// indexes it): P23 = -1, P33 = 0 for a perspective camera and P23 = 0, P33 = 1 for an
// orthographic one, so solving for z covers both. The sky gives fx_far, and the result is
// clamped to [0, fx_far], so that an infinite far plane (ndc z = 1 maps to z = -Inf) or the
// rounding of d just below 1 never yields Inf.
float fx_linear_depth(float d) {
  if (fx_is_sky(d)) return fx_far;
  float ndc = 2.0 * max(d, 0.0) - 1.0;
  float num = ndc * fx_proj[3][3] - fx_proj[3][2];
  float den = ndc * fx_proj[2][3] - fx_proj[2][2];
  float z = num / den;
  // A denominator of 0 (d at the far plane of an infinite projection) gives +-Inf or NaN here;
  // both end at fx_far through the clamp below, NaN by the comparison.
  return z < fx_far ? max(z, 0.0) : fx_far;
}

// The view-space ray through uv: the points of ndc z = -1 (near plane) and ndc z = 0, which are
// finite for any projection, even an infinite one.
void fx_camera_ray_points_(vec2 uv, out vec3 a, out vec3 b) {
  vec2 ndc = 2.0 * uv - 1.0;
  vec4 pa = fx_inv_proj * vec4(ndc, -1.0, 1.0);
  vec4 pb = fx_inv_proj * vec4(ndc, 0.0, 1.0);
  a = pa.xyz / pa.w;
  b = pb.xyz / pb.w;
}

// The view-space position (the camera looks down -z) of the point at uv and window depth d: the
// point of the ray through uv at view z = -fx_linear_depth(d). Found on the ray rather than by
// unprojecting (uv, d) directly, so that d = 1 of an infinite projection (where the
// unprojection divides by w = 0) gives a finite point at fx_far.
vec3 fx_view_position(vec2 uv, float d) {
  vec3 a, b;
  fx_camera_ray_points_(uv, a, b);
  vec3 dir = b - a;
  float t = dir.z != 0.0 ? (-fx_linear_depth(d) - a.z) / dir.z : 0.0;
  return a + t * dir;
}

vec3 fx_world_position(vec2 uv, float d) {
  return (fx_inv_view * vec4(fx_view_position(uv, d), 1.0)).xyz;
}

// The eye in world space: the translation of the camera's world matrix.
vec3 fx_camera_position() { return fx_inv_view[3].xyz; }

// The world-space unit direction of the view ray through uv, from the eye for a perspective
// camera; an orthographic camera's rays are all parallel, along its forward axis.
vec3 fx_view_ray(vec2 uv) {
  vec3 a, b;
  fx_camera_ray_points_(uv, a, b);
  return normalize(mat3(fx_inv_view) * (b - a));
}

// The distance from the camera to the point at uv and depth d, along the view ray: from the eye
// for a perspective camera, from the camera's plane (view z = 0) for an orthographic one. This
// is what fog and absorption integrate over. The linear depth divided by the cosine between the
// ray and the view axis.
float fx_view_distance(vec2 uv, float d) {
  vec3 a, b;
  fx_camera_ray_points_(uv, a, b);
  vec3 dir = normalize(b - a);
  return fx_linear_depth(d) / max(-dir.z, 1e-6);
}

// Where a world point was on screen last frame, in uv, from fx_prev_view_proj. A point behind
// last frame's camera (clip w <= 0) has no such place: it gives (-1, -1), outside [0, 1].
vec2 fx_prev_uv(vec3 world) {
  vec4 clip = fx_prev_view_proj * vec4(world, 1.0);
  if (!(clip.w > 0.0)) return vec2(-1.0);
  return 0.5 * clip.xy / clip.w + 0.5;
}

#endif
