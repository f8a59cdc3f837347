// Caustics and Beer-Lambert absorption (effect.json has the formulas; docs/effects/underwater.md
// derives them). tests/reference/underwater.h is the CPU twin.
#include "../common/noise.glsl"

// A web of bright lines in [0, 1]: the ridges of gradient noise (where it crosses 0), sharpened
// by the 8th power, of two layers moving differently, so the lines drift and re-form like light
// focused by a moving water surface.
float caustic_light(vec2 uv) {
  vec2 q = vec2(uv.x * fx_resolution.x / fx_resolution.y, uv.y) * caustic_scale;
  float t = caustic_speed * fx_time;
  float a = fx_gradient_noise(vec3(q, t));
  float b = fx_gradient_noise(vec3(q * 1.37 + vec2(17.3, 5.1), 0.7 * t + 11.0));
  float ra = pow(clamp(1.0 - abs(a), 0.0, 1.0), 8.0);
  float rb = pow(clamp(1.0 - abs(b), 0.0, 1.0), 8.0);
  return 0.5 * (ra + rb);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  float d = use_depth > 0 ? fx_fetch(dist, pixel).r : water_distance;
  vec3 lit = caustics > 0.0 ? c.rgb * (1.0 + caustics * caustic_light(uv)) : c.rgb;
  // exp(-a D) underflows to exactly 0 for large a D (the sky at fx_far): the water's colour then,
  // whatever the surface held, so Inf gives no NaN.
  vec3 t = exp(-absorption * max(d, 0.0));
  vec3 rgb = lit * t + water_color * (1.0 - t);
  return vec4(mix(water_color, rgb, greaterThan(t, vec3(0.0))), c.a);
}
