// Sharpening. `blurred` is the input through gaussian_blur's two passes (effect.json borrows
// effects/gaussian_blur/gaussian.glsl for them), used by the unsharp mask only.
#include "../common/color.glsl"

// Unsharp mask: x + amount * (x - blur(x)). A pixel whose blur is not finite (a NaN or Inf
// within 3 sigma) keeps its value, so a bad pixel does not spread. The result never goes below
// min(x, 0): the dark side of a halo around a very bright pixel stops at black instead of
// turning into negative light.
vec4 unsharpMask(vec4 x, vec4 b) {
  vec4 r = x;
  for (int k = 0; k < 3; ++k)
    if (fx_is_finite(x[k]) && fx_is_finite(b[k]))
      r[k] = max(x[k] + amount * (x[k] - b[k]), min(x[k], 0.0));
  return r;
}

// Contrast-adaptive sharpening after the description of AMD FidelityFX CAS (docs/effects/
// sharpen.md): per channel, the 3x3 minimum mn and maximum mx give an adaptation
// amp = sqrt(mn / mx) in [0, 1] (1 on flat areas, 0 where the neighbourhood already spans down to
// black); the lobe weight is w = -amp * amount / 5, and the result the normalised cross filter
// (c + w (n + s + e + west)) / (1 + 4 w). CAS's headroom term min(mn, 1 - mx) assumes values in
// [0, 1]; linear HDR has no ceiling, so only the ratio is kept, and, as for the unsharp mask,
// the result stops at min(c, 0) (next to 1e6 a lobe of weight ~1e-4 would still reach -100).
// Non-finite neighbours count as the centre (they add nothing); a non-finite centre passes.
vec4 casSharpen(ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  vec4 r = c;
  float sharp = min(amount, 1.0);
  for (int k = 0; k < 3; ++k) {
    if (!fx_is_finite(c[k])) continue;
    float mn = c[k], mx = c[k], cross = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        float v = fx_fetch(src, pixel + ivec2(dx, dy))[k];
        if (!fx_is_finite(v)) v = c[k];
        mn = min(mn, v);
        mx = max(mx, v);
        if (abs(dx) + abs(dy) == 1) cross += v;
      }
    float amp = mx > 0.0 ? sqrt(clamp(mn / mx, 0.0, 1.0)) : 0.0;
    float w = -0.2 * amp * sharp;
    r[k] = max((c[k] + w * cross) / (1.0 + 4.0 * w), min(c[k], 0.0));
  }
  return r;
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 x = fx_fetch(src, pixel);
  if (amount == 0.0) return x;
  if (method == METHOD_CAS) return casSharpen(pixel);
  return unsharpMask(x, fx_fetch(blurred, pixel));
}
