// Colour grade in one pass; the order of operations is documented in effect.json and mirrored by
// tests/reference/color_grade.h.
#include "../common/color.glsl"

// The LUT at `e` (in the LUT's own space). Inside [DOMAIN_MIN, DOMAIN_MAX] this is the trilinear
// lookup of cube_lut.h's sampleCube: texel centres sit at (i + 0.5) / N. Outside, the LUT is read
// at the clamped value and the excess is added back, so values beyond the domain (HDR, negatives)
// keep their distance from it and an identity LUT is an identity everywhere.
vec3 lut_lookup(vec3 e) {
  vec3 lo = lut_domain_min, hi = lut_domain_max;
  vec3 inside = clamp(e, lo, hi);
  vec3 t = (inside - lo) / (hi - lo);
  float n = lut_size.x;
  vec3 coord = (t * (n - 1.0) + 0.5) / n;
  return fx_sample(lut, coord).rgb + (e - inside);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 s = fx_fetch(src, pixel);
  vec3 c = fx_sanitize(s.rgb, vec3(0.0));
  c *= balance * exp2(brightness);
  if (contrast != 1.0) {
    // Power curve around linear mid grey, odd-symmetric for negatives; 0 stays 0.
    vec3 m = abs(c) / 0.18;
    c = mix(vec3(0.0), sign(c) * 0.18 * pow(m, vec3(contrast)), greaterThan(m, vec3(0.0)));
  }
  float y = fx_luminance(c);
  // Skipped at 1: Y + (c - Y) * 1 is not c in fp32 (2^-10 next to 60000 rounds to 0).
  if (saturation != 1.0) c = y + (c - y) * saturation;
  if (hue_shift != 0.0) c = fx_hue_rotate(c, hue_shift);
  if (lut_strength > 0.0) {
    bool srgb = lut_space == LUT_SPACE_SRGB;
    vec3 graded = lut_lookup(srgb ? fx_srgb_oetf(c) : c);
    if (srgb) graded = fx_srgb_eotf(graded);
    c = mix(c, graded, lut_strength);
  }
  return vec4(fx_sanitize(c, vec3(0.0)), s.a);
}
