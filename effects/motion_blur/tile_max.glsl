// The longest blur half-vector of each 8x8 tile of the pack pass, and the shortest length (for
// the gather's fast path): (h.x, h.y, min |h|, 0). The tile grid is this output's
// grid (max(1, floor(size / 8)) tiles a side); the last tile of a row or column also takes the
// pixels that are left over (up to 7), so that every pixel belongs to exactly one tile.
#include "motion_blur_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  ivec2 size = ivec2(pk_size.xy);
  ivec2 tiles = ivec2(fx_resolution);
  ivec2 lo = pixel * MB_TILE;
  ivec2 hi = mix(lo + MB_TILE, size, equal(pixel, tiles - 1));
  hi = min(hi, size);
  vec2 best = vec2(0.0);
  float shortest = float(max_blur);
  for (int y = lo.y; y < hi.y; ++y)
    for (int x = lo.x; x < hi.x; ++x) {
      vec2 h = fx_fetch(pk, ivec2(x, y)).xy;
      best = mb_longer(best, h);
      shortest = min(shortest, length(h));
    }
  return vec4(best, shortest, 0.0);
}
