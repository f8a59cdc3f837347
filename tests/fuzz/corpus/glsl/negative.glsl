vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  return vec4(mix(c.rgb, 1.0 - c.rgb, amount), c.a);
}
