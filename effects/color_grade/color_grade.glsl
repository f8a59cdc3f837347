// Colour grade in one pass; the order of operations is documented in effect.json and mirrored by
// tests/reference/color_grade.h.
#include "../common/color.glsl"

// Tetrahedral interpolation (Kasson, Nin, Plouffe, Hafner, "Performing color space conversions
// with three-dimensional linear interpolation", J. Electronic Imaging 4(3), 1995) at lattice
// coordinate p in [0, N-1]^3. The cell's diagonal from corner 000 to 111 and the order of the
// fractional coordinates f1 >= f2 >= f3 (axes a1, a2, a3) pick one of 6 tetrahedra: 000, 000 +
// a1, 000 + a1 + a2, 111. Its barycentric weights are 1 - f1, f1 - f2, f2 - f3 and f3, so a
// lattice point (all f 0 or 1) returns its own texel exactly, and an affine LUT is reproduced
// exactly. Four texelFetches with fp32 weights: no filter precision involved.
vec3 lut_tetrahedral(vec3 p, float n) {
  vec3 base = min(floor(p), vec3(n - 2.0));
  vec3 f = p - base;
  ivec3 i = ivec3(base);
  ivec3 a1, a2;  // the first axis, and the first two axes, to step along
  vec3 w;        // f1, f2, f3
  if (f.r >= f.g) {
    if (f.g >= f.b) {
      a1 = ivec3(1, 0, 0), a2 = ivec3(1, 1, 0), w = f.rgb;
    } else if (f.r >= f.b) {
      a1 = ivec3(1, 0, 0), a2 = ivec3(1, 0, 1), w = f.rbg;
    } else {
      a1 = ivec3(0, 0, 1), a2 = ivec3(1, 0, 1), w = f.brg;
    }
  } else {
    if (f.b >= f.g) {
      a1 = ivec3(0, 0, 1), a2 = ivec3(0, 1, 1), w = f.bgr;
    } else if (f.b >= f.r) {
      a1 = ivec3(0, 1, 0), a2 = ivec3(0, 1, 1), w = f.gbr;
    } else {
      a1 = ivec3(0, 1, 0), a2 = ivec3(1, 1, 0), w = f.grb;
    }
  }
  return (1.0 - w.x) * texelFetch(lut, i, 0).rgb + (w.x - w.y) * texelFetch(lut, i + a1, 0).rgb +
         (w.y - w.z) * texelFetch(lut, i + a2, 0).rgb + w.z * texelFetch(lut, i + 1, 0).rgb;
}

// The LUT at `e` (in the LUT's own space). Inside [DOMAIN_MIN, DOMAIN_MAX] this is the trilinear
// lookup of cube_lut.h's sampleCube (or the tetrahedral one above): texel centres sit at (i + 0.5) / N. Outside, the LUT is read
// at the clamped value and the excess is added back, so values beyond the domain (HDR, negatives)
// keep their distance from it and an identity LUT is an identity everywhere.
vec3 lut_lookup(vec3 e) {
  vec3 lo = lut_domain_min, hi = lut_domain_max;
  vec3 inside = clamp(e, lo, hi);
  vec3 t = (inside - lo) / (hi - lo);
  float n = lut_size.x;
  if (lut_interp == LUT_INTERP_TETRAHEDRAL) return lut_tetrahedral(t * (n - 1.0), n) + (e - inside);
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
