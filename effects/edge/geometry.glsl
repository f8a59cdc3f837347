// Geometry edges from the scene buffers (docs/shading.md): silhouettes and creases, as one
// strength in [0, 1]. Runs only when the `geometry` parameter is 1 (it is this pass's repeat count).
#include "../common/color.glsl"

// View distance from window depth d in [0, 1] of a GL projection: z = n f / (f - d (f - n)),
// the far plane at d = 1 (where nothing is drawn). Non-finite depth counts as the far plane.
float viewDepth(ivec2 p) {
  float d = fx_fetch(depth, p).r;
  if (!fx_is_finite(d)) d = 1.0;
  d = clamp(d, 0.0, 1.0);
  return fx_near * fx_far / (fx_far - d * (fx_far - fx_near));
}

// The unit normal and whether geometry was drawn there (w = 1; 0 for background or non-finite).
vec4 surfaceNormal(ivec2 p) {
  vec4 n = fx_fetch(normal, p);
  bool ok = n.w > 0.5;
  for (int k = 0; k < 3; ++k) ok = ok && fx_is_finite(n[k]);
  return ok ? vec4(n.xyz, 1.0) : vec4(0.0);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  const ivec2 nb[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
  // Silhouette: inverse depth 1/z is linear across a plane in screen space, so its second
  // difference is 0 on any plane, however slanted, and large where a nearer surface ends. Only
  // the nearer side counts (2/z above the neighbours' sum), so the line is one pixel wide. The
  // jump is relative to this pixel's 1/z.
  float wc = 1.0 / viewDepth(pixel);
  float jump = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    float wm = 1.0 / viewDepth(pixel - nb[2 * axis]), wp = 1.0 / viewDepth(pixel + nb[2 * axis]);
    jump = max(jump, (2.0 * wc - wm - wp) / wc);
  }
  // Crease: the angle to a neighbour's normal, as 1 - cos, on both sides of the fold.
  vec4 n = surfaceNormal(pixel);
  float turn = 0.0;
  for (int k = 0; k < 4; ++k) {
    vec4 m = surfaceNormal(pixel + nb[k]);
    if (n.w > 0.0 && m.w > 0.0) turn = max(turn, 1.0 - dot(n.xyz, m.xyz));
  }
  float creaseAt = 1.0 - cos(radians(crease_angle));
  float creaseFull = 1.0 - cos(radians(min(2.0 * crease_angle, 180.0)));
  float silhouette = smoothstep(depth_threshold, 2.0 * depth_threshold, jump);
  float crease = smoothstep(creaseAt, max(creaseFull, creaseAt + 1e-6), turn);
  return vec4(max(silhouette, crease), 0.0, 0.0, 1.0);
}
