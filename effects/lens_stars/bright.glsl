// The bright pass at half resolution: bloom's soft-knee threshold (docs/effects/bloom.md) of
// each of the 2x2 full-resolution pixels under this one, averaged, so the half-resolution
// image holds a quarter of the full-resolution energy per pixel. Non-finite pixels count as 0
// and values clamp to [0, 65504] (bloom_sanitize), so one bad pixel cannot spread.
#include "../bloom/bloom_common.glsl"

vec3 lens_threshold(vec3 c) {
  c = bloom_sanitize(c);
  float br = max(c.r, max(c.g, c.b));
  float k = threshold * knee;
  float soft = clamp(br - threshold + k, 0.0, 2.0 * k);
  soft = soft * soft / (4.0 * k + 1e-5);
  return c * (max(soft, br - threshold) / max(br, 1e-5));
}

vec4 effect(vec2 uv, ivec2 pixel) {
  ivec2 p = 2 * pixel;
  vec3 sum = lens_threshold(fx_fetch(src, p).rgb) + lens_threshold(fx_fetch(src, p + ivec2(1, 0)).rgb) +
             lens_threshold(fx_fetch(src, p + ivec2(0, 1)).rgb) +
             lens_threshold(fx_fetch(src, p + ivec2(1, 1)).rgb);
  return vec4(min(0.25 * sum, vec3(65504.0)), 0.0);
}
