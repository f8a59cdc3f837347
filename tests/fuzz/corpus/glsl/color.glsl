// Colour helpers shared by the effect library. Linear-light Rec.709/sRGB primaries throughout.
// The CPU references in tests/reference/color.h implement the same formulas in double precision.
#ifndef FX_COMMON_COLOR_GLSL
#define FX_COMMON_COLOR_GLSL

// The largest finite rgba16f value: effects clamp to it so that fp16 intermediates and history
// textures never hold Inf.
const float FX_HALF_MAX = 65504.0;

// Exact piecewise sRGB transfer functions of IEC 61966-2-1 (the constants of engine/core/srgb.h).
// The linear segments extend to negative values, so both are odd-symmetric around 0 there.
float fx_srgb_oetf(float v) {
  return v <= 0.0031308 ? v * 12.92 : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}
vec3 fx_srgb_oetf(vec3 v) {
  return vec3(fx_srgb_oetf(v.r), fx_srgb_oetf(v.g), fx_srgb_oetf(v.b));
}
float fx_srgb_eotf(float v) {
  return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}
vec3 fx_srgb_eotf(vec3 v) {
  return vec3(fx_srgb_eotf(v.r), fx_srgb_eotf(v.g), fx_srgb_eotf(v.b));
}

// Relative luminance with the Rec.709 / sRGB weights (ITU-R BT.709-6, item 3.2).
float fx_luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

// Tested on the bits: compilers may assume floats are finite and fold isnan()/isinf() away.
bool fx_is_finite(float x) { return (floatBitsToUint(x) & 0x7f800000u) != 0x7f800000u; }
bool fx_is_nan(float x) { return (floatBitsToUint(x) & 0x7fffffffu) > 0x7f800000u; }

// Non-finite channels become `fallback`; finite ones are clamped to +-FX_HALF_MAX.
vec3 fx_sanitize(vec3 c, vec3 fallback) {
  vec3 r;
  for (int k = 0; k < 3; ++k)
    r[k] = fx_is_finite(c[k]) ? clamp(c[k], -FX_HALF_MAX, FX_HALF_MAX) : fallback[k];
  return r;
}

// Degrees wrapped into [0, 360).
float fx_wrap_hue(float h) {
  h -= 360.0 * floor(h / 360.0);
  return h >= 360.0 ? h - 360.0 : h;  // floor() rounding can leave exactly 360
}

// RGB in [0, 1] -> (hue in degrees [0, 360), saturation, lightness), after CSS Color 4 section 7
// (https://www.w3.org/TR/css-color-4/#rgb-to-hsl). Grey (max == min) has hue 0 and saturation 0:
// nothing divides by zero.
vec3 fx_rgb_to_hsl(vec3 c) {
  float hi = max(c.r, max(c.g, c.b)), lo = min(c.r, min(c.g, c.b));
  float l = 0.5 * (hi + lo), d = hi - lo;
  if (!(d > 0.0)) return vec3(0.0, 0.0, l);
  float s = clamp(d / max(1.0 - abs(hi + lo - 1.0), d), 0.0, 1.0);  // denominator >= d > 0
  float h;
  if (hi == c.r)
    h = (c.g - c.b) / d + (c.g < c.b ? 6.0 : 0.0);
  else if (hi == c.g)
    h = (c.b - c.r) / d + 2.0;
  else
    h = (c.r - c.g) / d + 4.0;
  return vec3(fx_wrap_hue(h * 60.0), s, l);
}

// (hue in degrees, saturation, lightness) -> RGB, CSS Color 4 section 7
// (https://www.w3.org/TR/css-color-4/#hsl-to-rgb): continuous in the hue, any hue accepted.
vec3 fx_hsl_to_rgb(vec3 hsl) {
  float h = fx_wrap_hue(hsl.x), a = hsl.y * min(hsl.z, 1.0 - hsl.z);
  vec3 k = mod(vec3(0.0, 8.0, 4.0) + h / 30.0, 12.0);
  return hsl.z - a * clamp(min(k - 3.0, 9.0 - k), -1.0, 1.0);
}

// Rotation of an RGB vector about the grey axis (1,1,1)/sqrt(3) by `degrees` (Rodrigues'
// formula). Positive angles turn red towards yellow and green, as HSL hue does, and 120 maps red
// to green exactly; r+g+b is kept, and HDR values and negatives are well defined.
vec3 fx_hue_rotate(vec3 c, float degrees) {
  float a = radians(degrees), cs = cos(a), sn = sin(a);
  const float k = 0.57735026918962576;  // 1/sqrt(3)
  vec3 u = vec3(k);
  return c * cs + cross(u, c) * sn + u * dot(u, c) * (1.0 - cs);
}

#endif
