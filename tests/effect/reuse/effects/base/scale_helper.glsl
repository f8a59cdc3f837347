// Found next to scale.glsl, also when another effect borrows scale.glsl.
vec4 scaled(vec4 c) {
  c.SCALE_CHANNELS *= gain;
  return c;
}
