// acc_0 = x_0; acc_n = mix(x_n, acc_{n-1}, blend). tests/reference/motion_blur.h mirrors this.
#include "../common/color.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 x = fx_fetch(src, pixel);
  // History was written by this pass, so it is finite and within +-65504 already; the first
  // frame's history is cleared to 0, and a bad channel then falls back to 0.
  vec4 prev = fx_history_valid ? fx_fetch(accum, pixel) : vec4(0.0);
  vec4 clean;
  for (int k = 0; k < 4; ++k)
    clean[k] = fx_is_finite(x[k]) ? clamp(x[k], -FX_HALF_MAX, FX_HALF_MAX) : prev[k];
  return fx_history_valid ? mix(clean, prev, blend) : clean;
}
