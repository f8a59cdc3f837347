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
  float z = viewDepth(pixel);
  vec4 n = surfaceNormal(pixel);
  // Silhouette: some neighbour is farther by more than depth_threshold of this pixel's depth,
  // so the line lies on the nearer surface, one pixel wide. Crease: the angle to a neighbour's
  // normal, as 1 - cos, on both sides of the fold.
  float jump = 0.0, turn = 0.0;
  for (int k = 0; k < 4; ++k) {
    jump = max(jump, (viewDepth(pixel + nb[k]) - z) / z);
    vec4 m = surfaceNormal(pixel + nb[k]);
    if (n.w > 0.0 && m.w > 0.0) turn = max(turn, 1.0 - dot(n.xyz, m.xyz));
  }
  float creaseAt = 1.0 - cos(radians(crease_angle));
  float creaseFull = 1.0 - cos(radians(min(2.0 * crease_angle, 180.0)));
  float silhouette = smoothstep(depth_threshold, 2.0 * depth_threshold, jump);
  float crease = smoothstep(creaseAt, max(creaseFull, creaseAt + 1e-6), turn);
  return vec4(max(silhouette, crease), 0.0, 0.0, 1.0);
}
