// See effect.json: blue noise and gradient noise at every pixel.
#define FX_BLUE_NOISE blue_noise
#include "../../../effects/common/noise.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  if (what == WHAT_BLUE) return fx_blue_noise(pixel);
  if (what == WHAT_BLUE_FRAME) return fx_blue_noise_frame(pixel);
  // Coordinates exact in fp32 (eighths and quarters), so the reference sees the same point.
  vec2 q = vec2(pixel) / 8.0;
  return vec4(fx_gradient_noise(vec3(q, 0.25 * float(fx_frame))),
              fx_gradient_noise(vec3(q - 40.5, 3.75)), 0.0, 0.0);
}
