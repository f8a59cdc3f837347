// NaN, +Inf and -Inf made from their bit patterns, so that no compiler folds them away.
vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  if (fx_frame == 0 || fx_frame % every != 0 || (pixel.x + 2 * pixel.y) % 4 != 0) return c;
  const uint bits[3] = uint[3](0x7fc00000u, 0x7f800000u, 0xff800000u);
  float bad = uintBitsToFloat(bits[(pixel.x / 4 + pixel.y) % 3]);
  return vec4(bad, bad, bad, c.a);
}
