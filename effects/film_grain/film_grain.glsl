// Film grain: zero-mean, unit-variance lattice noise that changes every frame, scaled by a
// luminance response. effect.json's description states the model; tests/reference/film_grain.h
// mirrors it and tests/effects/test_film_grain.cpp checks its statistics.
#include "../common/color.glsl"
#include "../common/noise.glsl"

// A near-Gaussian value of mean 0 and variance 1 for lattice point `k` of this frame: the sum
// of four independent uniforms (Irwin-Hall, variance 4/12) minus 2, times sqrt(3).
float grain_value(ivec2 k) {
  vec4 u = fx_white_noise(k, fx_frame, uint(seed));
  return (u.x + u.y + u.z + u.w - 2.0) * 1.7320508075688772;
}

// The grain at a pixel: the four lattice values around it blended with smoothstep weights and
// renormalised, sum(w n) / sqrt(sum w^2), so its variance is 1 wherever the pixel falls in its
// cell. The lattice moves by a random fraction of a cell every frame so no grid shows over time.
float grain(ivec2 pixel) {
  vec2 shift = fx_white_noise(ivec2(0), fx_frame, uint(seed) + 65536u).xy;
  vec2 q = (vec2(pixel) + 0.5) / size + shift;
  vec2 cell = floor(q), f = q - cell;
  vec2 s = f * f * (3.0 - 2.0 * f);
  ivec2 k = ivec2(cell);
  float w00 = (1.0 - s.x) * (1.0 - s.y), w10 = s.x * (1.0 - s.y);
  float w01 = (1.0 - s.x) * s.y, w11 = s.x * s.y;
  float sum = w00 * grain_value(k) + w10 * grain_value(k + ivec2(1, 0)) +
              w01 * grain_value(k + ivec2(0, 1)) + w11 * grain_value(k + ivec2(1, 1));
  // sum w^2 >= 1/4 (the weights sum to 1 over four points), so this never divides by 0.
  return sum * inversesqrt(w00 * w00 + w10 * w10 + w01 * w01 + w11 * w11);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  float g = grain(pixel);
  if (space == SPACE_DISPLAY) {
    float l = dot(c.rgb, vec3(0.2126, 0.7152, 0.0722));  // luma of the encoded values
    if (!fx_is_finite(l)) return c;
    l = clamp(l, 0.0, 1.0);
    return vec4(c.rgb + amount * 2.0 * sqrt(l * (1.0 - l)) * g, c.a);
  }
  // Below fp32's smallest normal value, 0.18 / y overflows to Inf, and GPUs that flush
  // denormals to 0 would see black anyway, so such pixels count as black on every GPU.
  float y = fx_luminance(c.rgb);
  if (!(y >= 1.17549435e-38) || !fx_is_finite(y)) return c;
  return vec4(c.rgb * max(0.0, 1.0 + amount * sqrt(0.18 / y) * g), c.a);
}
