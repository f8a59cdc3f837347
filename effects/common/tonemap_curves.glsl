// Tone mapping operators shared by effects/tonemap's passes: linear scene light (>= 0) ->
// linear display light in [0, 1]. The CPU reference is tests/reference/tonemap.h; keep the two
// in step.
#ifndef FX_TONEMAP_CURVES_GLSL
#define FX_TONEMAP_CURVES_GLSL

// Reinhard, Stark, Shirley, Ferwerda, "Photographic Tone Reproduction for Digital Images"
// (SIGGRAPH 2002), eq. 3 and eq. 4, applied per channel.
vec3 tm_reinhard(vec3 x) { return x / (1.0 + x); }
vec3 tm_reinhard_extended(vec3 x, float w) {
  return min(x * (1.0 + x / (w * w)) / (1.0 + x), vec3(1.0));  // x = w maps to 1
}

// Krzysztof Narkowicz, "ACES Filmic Tone Mapping Curve" (2016),
// https://knarkowicz.wordpress.com/2016/01/06/aces-filmic-tone-mapping-curve/ (no 0.6 pre-scale).
vec3 tm_aces_narkowicz(vec3 x) {
  return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// Stephen Hill's fit of the ACES RRT + sRGB ODT, as published in MJP's BakingLab, ACES.hlsl
// (https://github.com/TheRealMJP/BakingLab/blob/master/BakingLab/ACES.hlsl). Rows of the HLSL
// matrices written as dot products.
// The fit's three steps apart, so that the LUT curve (curve "lut") can bake the middle one.
vec3 tm_hill_in(vec3 c) {  // sRGB => XYZ => D65_2_D60 => AP1 => RRT_SAT
  return vec3(dot(vec3(0.59719, 0.35458, 0.04823), c), dot(vec3(0.07600, 0.90834, 0.01566), c),
              dot(vec3(0.02840, 0.13383, 0.83777), c));
}
vec3 tm_hill_fit(vec3 v) {  // RRTAndODTFit, per channel
  vec3 a = v * (v + 0.0245786) - 0.000090537;
  vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
  return a / b;
}
vec3 tm_hill_out(vec3 v) {  // ODT_SAT => XYZ => D60_2_D65 => sRGB
  v = vec3(dot(vec3(1.60475, -0.53108, -0.07367), v), dot(vec3(-0.10208, 1.10813, -0.00605), v),
           dot(vec3(-0.00327, -0.07276, 1.07602), v));
  return clamp(v, 0.0, 1.0);
}
vec3 tm_aces_hill(vec3 c) { return tm_hill_out(tm_hill_fit(tm_hill_in(c))); }

// John Hable, "Uncharted 2: HDR Lighting" (GDC 2010) and "Filmic Tonemapping Operators"
// (http://filmicworlds.com/blog/filmic-tonemapping-operators/): A..F, the exposure bias of 2 and
// the division by the curve at the white point W. Hable writes the curve as
// (x(Ax + CB) + DE) / (x(Ax + B) + DF) - E/F; over one denominator the constant terms cancel
// exactly, so this form is 0 at 0 and keeps fp32's relative precision near black.
vec3 hable_curve(vec3 x) {
  const float A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
  return x * (A * (F - E) * x + B * (C * F - E)) / (F * (x * (A * x + B) + D * F));
}
vec3 tm_hable(vec3 x, float w) {
  return clamp(hable_curve(2.0 * x) / hable_curve(vec3(w)).x, 0.0, 1.0);
}

// Khronos PBR Neutral, as specified in
// https://github.com/KhronosGroup/ToneMapping/blob/main/PBR_Neutral/README.md (F90 = 0.04,
// Ks = 0.8 - F90, Kd = 0.15; the compressed colour is mixed towards [pn, pn, pn]).
vec3 tm_pbr_neutral(vec3 c) {
  const float ks = 0.8 - 0.04, kd = 0.15;
  float x = min(c.r, min(c.g, c.b));
  // c - f with f = x - 6.25 x^2 below 0.08, grouped so the darkest channel gets exactly
  // 6.25 x^2 instead of the rounding of x - (x - 6.25 x^2).
  c = x < 0.08 ? (c - x) + 6.25 * x * x : c - 0.04;
  float p = max(c.r, max(c.g, c.b));
  if (p <= ks) return c;
  const float d = 1.0 - ks;
  float pn = 1.0 - d * d / (p + d - ks);
  // The spec's c (pn/p) g + pn (1 - g) with g = 1 / (q + 1), q = kd (p - pn), rearranged so that
  // neither 1 - g nor p - pn (= u^2 / (u + d), u = p - ks) cancels in fp32.
  float u = p - ks, q = kd * u * u / (u + d);
  return clamp((c * (pn / p) + pn * q) / (q + 1.0), 0.0, 1.0);
}

// AgX (Troy Sobotka, https://github.com/sobotka/AgX), the "minimal" approximation by Benjamin
// Wrensch (https://iolite-engine.com/blog_posts/minimal_agx_implementation): inset matrix,
// log2 encoding over [-12.47393, 4.026069] EV, a 6th-order polynomial fit of the default
// contrast sigmoid, outset (inverse inset) matrix, then the 2.2 display power back to linear.
// The three steps apart, as for Hill's fit: the sigmoid is what curve "lut" bakes.
vec3 tm_agx_in(vec3 c) {  // inset
  return vec3(dot(vec3(0.842479062253094, 0.0784335999999992, 0.0792237451477643), c),
              dot(vec3(0.0423282422610123, 0.878468636469772, 0.0791661274605434), c),
              dot(vec3(0.0423756549057051, 0.0784336, 0.879142973793104), c));
}
vec3 tm_agx_sigmoid(vec3 v) {
  const float min_ev = -12.47393, max_ev = 4.026069;
  v = clamp(log2(max(v, vec3(1e-10))), min_ev, max_ev);  // log2(0) is undefined in GLSL
  v = (v - min_ev) / (max_ev - min_ev);
  vec3 v2 = v * v, v4 = v2 * v2;
  return 15.5 * v4 * v2 - 40.14 * v4 * v + 31.96 * v4 - 6.868 * v2 * v + 0.4298 * v2 +
         0.1191 * v - 0.00232;
}
vec3 tm_agx_out(vec3 v) {  // outset, then the 2.2 display power back to linear
  v = vec3(dot(vec3(1.19687900512017, -0.0980208811401368, -0.0990297440797205), v),
           dot(vec3(-0.0528968517574562, 1.15190312990417, -0.0989611768448433), v),
           dot(vec3(-0.0529716355144438, -0.0980434501171241, 1.15107367264116), v));
  return clamp(pow(max(v, vec3(0.0)), vec3(2.2)), 0.0, 1.0);
}
vec3 tm_agx(vec3 c) { return tm_agx_out(tm_agx_sigmoid(tm_agx_in(c))); }

// The curve that curve "lut" bakes (docs/effects/tonemap.md, "The LUT curve"): the operator
// itself for the per-channel ones; for aces_hill and agx the per-channel step between their
// matrices (Hill's fit, AgX's sigmoid). pbr_neutral is not per channel and bakes nothing.
vec3 tm_lut_curve(vec3 x) {
  if (operator == OPERATOR_REINHARD) return tm_reinhard(x);
  if (operator == OPERATOR_REINHARD_EXTENDED) return tm_reinhard_extended(x, white);
  if (operator == OPERATOR_ACES_NARKOWICZ) return tm_aces_narkowicz(x);
  if (operator == OPERATOR_ACES_HILL) return tm_hill_fit(x);
  if (operator == OPERATOR_HABLE) return tm_hable(x, hable_white);
  return tm_agx_sigmoid(x);
}

// The LUT's domain in stops of the exposed value, and the width of its texture: lut_size nodes
// spread evenly over [TM_LUT_MIN_STOPS, TM_LUT_MAX_STOPS] fill its first texels.
#define TM_LUT_MIN_STOPS -12.0
#define TM_LUT_MAX_STOPS 12.0
#define TM_LUT_TEXELS 4096.0

#endif  // FX_TONEMAP_CURVES_GLSL
