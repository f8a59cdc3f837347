// out = input + intensity * (sum of the levels) / levels. The input passes through untouched,
// even a NaN pixel: repairing scene values is not bloom's job, not spreading them is.
vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  return vec4(c.rgb + (intensity / float(levels)) * fx_fetch(bloom, pixel).rgb, c.a);
}
