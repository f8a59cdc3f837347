// resolution half, first step: output texel q is the mean of the 2x2 block at 2q of the input
// (the size halves with floor, as mip levels do, so an odd last row or column is dropped; reads
// past the border clamp to edge).
vec4 effect(vec2 uv, ivec2 pixel) {
  ivec2 p = 2 * pixel;
  return 0.25 * (fx_fetch(src, p) + fx_fetch(src, p + ivec2(1, 0)) + fx_fetch(src, p + ivec2(0, 1)) +
                 fx_fetch(src, p + ivec2(1, 1)));
}
