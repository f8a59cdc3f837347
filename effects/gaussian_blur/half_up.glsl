// resolution half, last step: the blurred half-resolution image read back at full resolution by
// one bilinear tap. Full pixel p sits at (p + 0.5) / 2 in the half image's own texel units (the
// inverse of the downsample's block mapping, also for odd sizes), so the fractions are 1/4 and
// 3/4, exact on every filter's grid; past the border the tap clamps to edge.
vec4 effect(vec2 uv, ivec2 pixel) {
  return fx_sample(src, (vec2(pixel) + 0.5) * 0.5 * src_size.zw);
}
