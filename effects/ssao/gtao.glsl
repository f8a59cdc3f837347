// The GTAO estimate (Jimenez et al. 2016, as docs/effects/ssao.md derives it): (visibility in
// [0, 1], linear view depth) per pixel, or with SSAO_HALF per texel of a half-resolution image. Everything is in view space (the camera
// looks down -z); screen +y is up, as uv and view y are.
#define FX_BLUE_NOISE blue_noise
#include "../common/camera.glsl"
#include "../common/color.glsl"
#include "../common/noise.glsl"
#include "ssao_common.glsl"

// The view-space point of the surface at pixel position `q` (pixel units, not necessarily a
// centre): the depth is filtered bilinearly, which is exact for a plane (window depth is affine
// in screen space for any plane), and the position is taken at q itself, so a sample stays in
// its slice instead of snapping to the nearest pixel centre.
vec3 ssao_point(vec2 q) {
  vec2 uv = q * depth_size.zw;
  return fx_view_position(uv, fx_sample(depth, uv).r);
}

// The unit view vector (towards the eye) at view-space point `pos`: the reverse of the ray,
// which is -z for an orthographic camera (fx_proj[3][3] == 1).
vec3 ssao_view_vector(vec3 pos) {
  return fx_proj[3][3] == 1.0 ? vec3(0.0, 0.0, 1.0) : normalize(-pos);
}

// The radius on screen in pixels of `radius` metres at linear depth z: the projection's y scale
// over clip w, which is z for a perspective camera and 1 for an orthographic one.
float ssao_screen_radius(float z) {
  float w = max(-fx_proj[2][3] * z + fx_proj[3][3], 1e-6);
  return radius * 0.5 * depth_size.y * fx_proj[1][1] / w;
}

// The normal in view space; one that is missing (w != 1) or not finite faces the camera.
vec3 ssao_normal(ivec2 pixel, vec3 v) {
  vec4 n = fx_fetch(normal, pixel);
  vec3 nv = mat3(fx_view) * n.xyz;
  float len = length(nv);
  if (!(n.w == 1.0) || !fx_is_finite(len) || !(len > 1e-6)) return v;
  return nv / len;
}

// One side's horizon cosine: the highest of `steps` samples along `omega` (a unit vector in
// pixels) from `centre` (the pixel's centre, in pixels), each blended towards `low` (the tangent
// plane's cosine) by the falloff weight of its distance.
float ssao_horizon(vec2 centre, vec3 pos, vec3 v, vec2 omega, float rpx, float jitter, int steps,
                   float low) {
  float falloff_range = falloff * radius;
  float falloff_from = radius - falloff_range;
  float h = low;
  for (int j = 0; j < steps; ++j) {
    // Steps squared towards the pixel (XeGTAO's distribution power 2), the first a pixel out.
    float s = (float(j) + jitter) / float(steps);
    float len = 1.0 + s * s * (rpx - 1.0);
    vec2 q = centre + omega * len;
    // Off the image (beyond the outer pixel centres) there is nothing to see: no occluder.
    if (any(lessThan(q, vec2(0.5))) || any(greaterThan(q, depth_size.xy - 0.5))) break;
    vec3 delta = ssao_point(q) - pos;
    float dist = length(delta);
    if (!(dist > 0.0)) continue;
    float c = dot(delta, v) / dist;
    float w = clamp((radius - dist) / falloff_range, 0.0, 1.0);
    if (dist <= falloff_from) w = 1.0;
    h = max(h, mix(low, c, w));
  }
  return h;
}

// The unit screen direction (pixels, +y up) in which the point pos + t dir moves as t grows
// from 0: the derivative of its projection, x_ndc = P00 x / w and y_ndc = P11 y / w with
// w = -z (perspective) or 1 (orthographic).
vec2 ssao_screen_direction(vec3 pos, vec3 dir) {
  float w = -fx_proj[2][3] * -pos.z + fx_proj[3][3];
  float dw = fx_proj[2][3] * dir.z;  // dw/dt (0 for orthographic)
  vec2 d = (dir.xy * w - pos.xy * dw) * vec2(fx_proj[0][0], fx_proj[1][1]) * depth_size.xy;
  float len = length(d);
  return len > 0.0 ? d / len : vec2(1.0, 0.0);
}

vec4 effect(vec2 uv, ivec2 pixel) {
#ifdef SSAO_HALF
  // At half resolution a texel is the exact estimate of the full-resolution pixel at twice its
  // coordinates (the first of the four it covers), from that pixel's own depth and normal, so
  // no depth is averaged across an edge. The search still steps in full-resolution pixels; the
  // blue noise is the texel's.
  ivec2 at = 2 * pixel;
  vec2 at_uv = (vec2(at) + 0.5) * depth_size.zw;
#else
  ivec2 at = pixel;
  vec2 at_uv = uv;
#endif
  float d = fx_fetch(depth, at).r;
  float z = fx_linear_depth(d);
  vec2 out_z = vec2(1.0, min(z, SSAO_MAX_DEPTH));
  if (fx_is_sky(d)) return vec4(out_z, 0.0, 0.0);
  vec3 pos = fx_view_position(at_uv, d);
  vec3 v = ssao_view_vector(pos);
  vec3 n = ssao_normal(at, v);
  float rpx = min(ssao_screen_radius(z), float(max_radius_px));
  if (!(rpx >= 1.0)) return vec4(out_z, 0.0, 0.0);
  ivec2 counts = ssao_slices_steps(quality);
  vec4 noise = fx_blue_noise(pixel);
  float visibility = 0.0;
  // Slices are spread evenly around v (not on the screen, where a perspective camera would
  // bunch them off axis and bias the mean over slices): t1, t2 span the plane normal to v
  // (v.z > 0 in front of the camera), and each slice's screen direction is where its plane,
  // which holds the eye, crosses the screen.
  vec3 t1 = normalize(vec3(v.z, 0.0, -v.x));
  vec3 t2 = cross(v, t1);
  vec2 centre = vec2(at) + 0.5;
  for (int k = 0; k < counts.x; ++k) {
    float phi = (float(k) + noise.r) * SSAO_PI / float(counts.x);
    vec3 ortho = cos(phi) * t1 + sin(phi) * t2;
    vec2 omega = ssao_screen_direction(pos, ortho);
    vec3 axis = normalize(cross(ortho, v));
    vec3 pn = n - axis * dot(n, axis);
    float pn_len = length(pn);
    if (!(pn_len > 1e-6)) continue;
    float cos_n = clamp(dot(pn, v) / pn_len, -1.0, 1.0);
    float nang = (dot(ortho, pn) < 0.0 ? -1.0 : 1.0) * acos(cos_n);
    float low_pos = cos(nang + 0.5 * SSAO_PI), low_neg = cos(nang - 0.5 * SSAO_PI);
    float c_pos = ssao_horizon(centre, pos, v, omega, rpx, noise.g, counts.y, low_pos);
    float c_neg = ssao_horizon(centre, pos, v, -omega, rpx, noise.g, counts.y, low_neg);
    float h_pos = nang + clamp(acos(clamp(c_pos, -1.0, 1.0)) - nang, -0.5 * SSAO_PI, 0.5 * SSAO_PI);
    float h_neg = nang + clamp(-acos(clamp(c_neg, -1.0, 1.0)) - nang, -0.5 * SSAO_PI, 0.5 * SSAO_PI);
    // The slice's cosine-weighted visible arc on either side (the paper's equation 10).
    float sin_n = sin(nang);
    float arc_pos = 0.25 * (cos_n + 2.0 * h_pos * sin_n - cos(2.0 * h_pos - nang));
    float arc_neg = 0.25 * (cos_n + 2.0 * h_neg * sin_n - cos(2.0 * h_neg - nang));
    visibility += pn_len * (arc_pos + arc_neg);
  }
  out_z.x = clamp(visibility / float(counts.x), 0.0, 1.0);
  return vec4(out_z, 0.0, 0.0);
}
