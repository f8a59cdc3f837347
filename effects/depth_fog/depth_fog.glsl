// Exponential and height fog by view distance (effect.json's description has the formulas;
// docs/effects/depth_fog.md derives them). tests/reference/depth_fog.h is the CPU twin.
#include "../common/camera.glsl"

// (1 - exp(-x)) / x for x >= 0, 1 at x = 0. Below 0.1 the subtraction would cancel (fp32 loses
// about 2^-24 / x of it), so a Taylor series is used there: its first omitted term, x^5 / 720,
// is below 1.4e-8 at x = 0.1.
float fog_attenuation_mean(float x) {
  if (x < 0.1) return 1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x * (1.0 / 120.0))));
  return (1.0 - exp(-x)) / x;
}

// The optical depth of `len` scene units of fog along a ray whose direction has world y
// component `ray_y`, the lower of its two ends at height `y_low`. The exponent of the density
// at y_low is capped at 60: e^60 times any density and length the parameters allow stays far
// below fp32's maximum, and such a tau makes T exactly 0 anyway.
float fog_optical_depth(float len, float y_low, float ray_y) {
  if (!(len > 0.0)) return 0.0;
  if (mode == MODE_EXPONENTIAL || height_falloff <= 0.0) return density * len;
  float sigma = density * exp(min(-height_falloff * (y_low - base_height), 60.0));
  return sigma * len * fog_attenuation_mean(height_falloff * abs(ray_y) * len);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  float d = fx_fetch(depth, pixel).r;
  if (fx_is_sky(d)) return sky == SKY_KEEP ? c : vec4(color, c.a);
  float dist = fx_view_distance(uv, d);
  float len = max(dist - start, 0.0);
  // The surface is at p; the fog starts len back along the ray towards the camera.
  vec3 ray = fx_view_ray(uv);
  float y_far = fx_world_position(uv, d).y;
  float y_near = y_far - ray.y * len;
  float t = exp(-fog_optical_depth(len, min(y_far, y_near), ray.y));
  if (!(t > 0.0)) return vec4(color, c.a);
  return vec4(c.rgb * t + color * (1.0 - t), c.a);
}
