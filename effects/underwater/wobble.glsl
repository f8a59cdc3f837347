// The wobble (effect.json): a read offset that waves across the image and in time. The offset's
// whole pixels go into the texel index and only the fraction into the bilinear weights, so the
// weights keep fp32 precision at any image size.
#include "../common/sampling.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  if (wobble <= 0.0) return fx_fetch(src, pixel);
  const float tau = 6.28318530717958648;
  float aspect = fx_resolution.x / fx_resolution.y;
  // fract() keeps the phases in [0, 1) so sin's argument stays small however long it runs.
  float phase_x = fract(wobble_frequency * uv.y + fract(wobble_speed * fx_time));
  float phase_y = fract(wobble_frequency * uv.x * aspect + fract(0.8 * wobble_speed * fx_time));
  vec2 offset = wobble * fx_resolution.y * vec2(sin(tau * phase_x), sin(tau * phase_y + 0.25 * tau));
  vec2 whole = floor(offset);
  return fx_bilinear_clamp(src, pixel + ivec2(whole), offset - whole);
}
