// Edge lines over the image: luma edges (Sobel or Scharr) and, with geometry = 1, the geometry
// pass's silhouettes and creases (`geom`; it is the input itself when that pass does not run).
// effects/neon borrows this file and geometry.glsl: it supplies the same names, with `color` and
// `image` as defines.
#include "../common/color.glsl"

// Display-referred luma: luminance through x / (1 + x) (HDR and 1e6 land below 1) and the sRGB
// curve, so a threshold is a visible step whatever the exposure. Negative luminance counts as 0.
float displayLuma(float luminance) {
  float l = clamp(luminance, 0.0, FX_HALF_MAX);
  return fx_srgb_oetf(l / (1.0 + l));
}

// Gradient magnitude of display luma at `pixel`. Sobel's (1, 2, 1) and Scharr's (3, 10, 3)
// smoothing weights are divided by their sums, 4 and 16, so that a step of height h between two
// columns reads h on both sides of it. Non-finite neighbours count as the centre, so a NaN pixel
// draws no ring around itself.
float lumaGradient(ivec2 pixel, float centre) {
  float l[9];
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      float lum = fx_luminance(fx_fetch(src, pixel + ivec2(dx, dy)).rgb);
      l[(dy + 1) * 3 + dx + 1] = fx_is_finite(lum) ? displayLuma(lum) : centre;
    }
  float side = operator == OPERATOR_SCHARR ? 3.0 : 1.0;
  float mid = operator == OPERATOR_SCHARR ? 10.0 : 2.0;
  float norm = 1.0 / (2.0 * side + mid);
  float gx = side * (l[2] - l[0]) + mid * (l[5] - l[3]) + side * (l[8] - l[6]);
  float gy = side * (l[6] - l[0]) + mid * (l[7] - l[1]) + side * (l[8] - l[2]);
  return norm * length(vec2(gx, gy));
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  if (!fx_is_finite(c.r) || !fx_is_finite(c.g) || !fx_is_finite(c.b)) return c;
  float e = 0.0;
  if (luma) {
    float g = lumaGradient(pixel, displayLuma(fx_luminance(c.rgb)));
    e = softness > 0.0 ? clamp((g - threshold) / softness, 0.0, 1.0) : step(threshold, g);
  }
  if (geometry > 0) e = max(e, clamp(fx_fetch(geom, pixel).r, 0.0, 1.0));
  // Written as a sum, not mix(), so that e = 1 gives exactly the line colour even over 1e6.
  return vec4(c.rgb * image * (1.0 - e) + color * e, c.a);
}
