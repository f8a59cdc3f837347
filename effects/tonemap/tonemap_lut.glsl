// The LUT of curve "lut": texel k < lut_size holds, in red, the baked curve at the exposed value
// 2^u with u spread evenly over [TM_LUT_MIN_STOPS, TM_LUT_MAX_STOPS] (node 0 at the minimum,
// node lut_size - 1 at the maximum), and in green the curve at 0, for the linear segment below
// the domain. Texels past lut_size are never read. Rendered every frame: 4096 texels.
#include "../common/tonemap_curves.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  if (pixel.x >= lut_size) return vec4(0.0);
  float u = TM_LUT_MIN_STOPS +
            (TM_LUT_MAX_STOPS - TM_LUT_MIN_STOPS) * float(pixel.x) / float(lut_size - 1);
  return vec4(tm_lut_curve(vec3(exp2(u))).r, tm_lut_curve(vec3(0.0)).r, 0.0, 1.0);
}
