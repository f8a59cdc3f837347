// Tone mapping: sanitise, expose, the operator (analytic, or its baked LUT for curve "lut"), then
// the exact sRGB OETF. The operators are in effects/common/tonemap_curves.glsl; the CPU reference
// is tests/reference/tonemap.h.
#include "../common/color.glsl"
#include "../common/tonemap_curves.glsl"

vec3 tm_analytic(vec3 x) {
  if (operator == OPERATOR_REINHARD) return tm_reinhard(x);
  if (operator == OPERATOR_REINHARD_EXTENDED) return tm_reinhard_extended(x, white);
  if (operator == OPERATOR_ACES_NARKOWICZ) return tm_aces_narkowicz(x);
  if (operator == OPERATOR_ACES_HILL) return tm_aces_hill(x);
  if (operator == OPERATOR_HABLE) return tm_hable(x, hable_white);
  if (operator == OPERATOR_PBR_NEUTRAL) return tm_pbr_neutral(x);
  return tm_agx(x);
}

// The baked curve at an exposed value x >= 0. Inside the domain, one linear tap over log2(x):
// node k of lut_size sits at texel k's centre. Above it, the last node (the curves are flat
// there to within 2.5e-4). Below 2^TM_LUT_MIN_STOPS, linear in x between the curve at 0 (the
// bake writes it into every texel's green) and the first node, so 0 maps exactly as analytic.
float tm_lut_at(float x) {
  const float lo = exp2(TM_LUT_MIN_STOPS);
  if (x < lo) {
    vec2 first = texelFetch(curve_lut, ivec2(0, 0), 0).rg;
    return mix(first.g, first.r, x / lo);
  }
  float t = clamp((log2(x) - TM_LUT_MIN_STOPS) / (TM_LUT_MAX_STOPS - TM_LUT_MIN_STOPS), 0.0, 1.0);
  float n = float(lut_size);
  return fx_sample(curve_lut, vec2((t * (n - 1.0) + 0.5) / TM_LUT_TEXELS, 0.5)).r;
}
vec3 tm_lut(vec3 x) { return vec3(tm_lut_at(x.r), tm_lut_at(x.g), tm_lut_at(x.b)); }

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  vec3 x;
  for (int k = 0; k < 3; ++k) x[k] = fx_is_nan(c[k]) ? 0.0 : clamp(c[k], 0.0, FX_HALF_MAX);
  x = min(x * exp2(exposure), vec3(FX_HALF_MAX));
  vec3 y;
  if (curve == CURVE_LUT && operator != OPERATOR_PBR_NEUTRAL) {
    if (operator == OPERATOR_ACES_HILL)
      y = tm_hill_out(tm_lut(tm_hill_in(x)));
    else if (operator == OPERATOR_AGX)
      y = tm_agx_out(tm_lut(tm_agx_in(x)));
    else
      y = tm_lut(x);
  } else {
    y = tm_analytic(x);
  }
  float a = fx_is_nan(c.a) ? 0.0 : clamp(c.a, 0.0, 1.0);
  return vec4(fx_srgb_oetf(clamp(y, 0.0, 1.0)), a);
}
