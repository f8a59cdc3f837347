// Posterize: a few levels per channel or of Oklab lightness, with optional dithering. The
// formulas are in effect.json's description; tests/reference/posterize.h mirrors them.
#include "../common/color.glsl"
#include "../common/noise.glsl"
#include "../common/oklab.glsl"

// The 8x8 Bayer index (0..63) of a pixel: the bits of x ^ y and y interleaved and reversed
// (Bayer 1973; the closed form of the recursive matrix), so every 2x2, 4x4 and 8x8 block holds
// evenly spread thresholds.
int bayer8(ivec2 p) {
  int y = p.y & 7, xy = (p.x & 7) ^ y;
  return ((xy & 1) << 5) | ((y & 1) << 4) | ((xy & 2) << 2) | ((y & 2) << 1) | ((xy & 4) >> 1) |
         ((y & 4) >> 2);
}

// The rounding threshold t in [0, 1) of this pixel.
float threshold(ivec2 pixel) {
  if (dither == DITHER_ORDERED) return (float(bayer8(pixel)) + 0.5) / 64.0;
  if (dither == DITHER_NOISE) return fx_white_noise(pixel, 0, 0x706f7374u).x;
  return 0.5;
}

float quantise(float v, float t) {
  if (levels <= 1) return 0.5;
  float n = float(levels - 1);
  return floor(v * n + t) / n;
}

// NaN -> 0, then clamped to [0, 1] (clamp() of NaN is undefined in GLSL; of +-Inf it is not).
float unit(float v) { return fx_is_nan(v) ? 0.0 : clamp(v, 0.0, 1.0); }

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 s = fx_fetch(src, pixel);
  vec3 c = vec3(unit(s.r), unit(s.g), unit(s.b));
  float t = threshold(pixel);
  if (mode == MODE_OKLAB_LIGHTNESS) {
    vec3 lab = fx_linear_to_oklab(fx_srgb_eotf(c));
    lab.x = quantise(clamp(lab.x, 0.0, 1.0), t);
    c = fx_srgb_oetf(clamp(fx_oklab_to_linear(lab), 0.0, 1.0));
  } else {
    c = vec3(quantise(c.r, t), quantise(c.g, t), quantise(c.b, t));
  }
  return vec4(c, s.a);
}
