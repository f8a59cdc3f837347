// Lateral chromatic aberration with N spectral samples and optional barrel distortion; the
// model is in effect.json's description and tests/reference/chromatic_aberration.h mirrors it.
#include "../common/color.glsl"

// Spectral position of sample i of `samples`: the middle of the i-th of N equal bins of (-1, 1).
float ca_position(int i) { return 2.0 * (float(i) + 0.5) / float(samples) - 1.0; }

// How strongly R, G and B respond at spectral position t: Gaussian bumps at 0.6, 0 and -0.6.
vec3 ca_response(float t) {
  vec3 d = (t - vec3(0.6, 0.0, -0.6)) / 0.35;
  return exp(-d * d);
}

// A texel with clamp-to-edge addressing, NaN and +-Inf made 0, the rest clamped to +-65504.
vec3 ca_texel(ivec2 q) { return fx_sanitize(fx_fetch(src, q).rgb, vec3(0.0)); }

// Bilinear read at a position in pixels (texel centres at integer + 0.5), from four sanitised
// fetches with fp32 weights (hardware filtering is less exact: docs/gl-notes.md).
vec3 ca_read(vec2 p) {
  vec2 b = p - 0.5, base = floor(b), f = b - base;
  ivec2 i = ivec2(base);
  vec3 lo = mix(ca_texel(i), ca_texel(i + ivec2(1, 0)), f.x);
  vec3 hi = mix(ca_texel(i + ivec2(0, 1)), ca_texel(i + ivec2(1, 1)), f.x);
  return mix(lo, hi, f.y);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec2 c = center * fx_resolution;
  float half_diagonal = 0.5 * length(fx_resolution);
  vec2 r = vec2(pixel) + 0.5 - c;
  r *= 1.0 + distortion * dot(r, r) / (half_diagonal * half_diagonal);  // barrel distortion
  // Without dispersion every sample reads the same point: read it once, with weight exactly 1,
  // so that amount 0 (and no distortion) returns the input bit for bit (docs/reliability.md).
  if (amount == 0.0) return vec4(ca_read(c + r), fx_fetch(src, pixel).a);
  vec3 total = vec3(0.0);
  for (int i = 0; i < samples; ++i) total += ca_response(ca_position(i));
  vec3 sum = vec3(0.0);
  for (int i = 0; i < samples; ++i) {
    float t = ca_position(i);
    vec3 w = ca_response(t) / total;  // each channel's weights sum to 1
    sum += w * ca_read(c + r * (1.0 + t * amount));
  }
  return vec4(sum, fx_fetch(src, pixel).a);
}
