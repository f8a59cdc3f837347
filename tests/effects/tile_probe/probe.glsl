// Reads inside the declared radius (1), outside it (reach), and between texels.
vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 near = fx_fetch(src, pixel + ivec2(1, -1)) - fx_fetch(src, pixel - ivec2(1, 0));
  vec4 far = fx_fetch(src, pixel + ivec2(reach, 0)) + fx_fetch(src, pixel - ivec2(0, reach));
  return near + 0.5 * far + fx_sample(src, uv + 0.37 * fx_texel);
}
