// Near-field dilation, step 1 (Jimenez 2014, "tile max"): the largest near CoC (the magnitude of
// the most negative CoC) over a tile of kDofTile x kDofTile half-resolution pixels. The last
// tile of a row or column also takes the remainder, so the tiles cover the whole image.
// Output: r the near CoC in half-resolution pixels (>= 0).
#include "dof_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  ivec2 tiles = ivec2(fx_resolution), size = ivec2(src_size.xy);
  ivec2 lo = pixel * kDofTile;
  ivec2 hi = mix(lo + kDofTile, size, equal(pixel, tiles - 1));
  float near = 0.0;
  for (int y = lo.y; y < hi.y; ++y)
    for (int x = lo.x; x < hi.x; ++x) near = max(near, -fx_fetch(src, ivec2(x, y)).a);
  return vec4(near, 0.0, 0.0, 1.0);
}
