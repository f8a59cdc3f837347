// One axis (MB_DIR) of the neighbour max: the longest half-vector among the tiles within
// mb_tile_reach() tiles along that axis. Run along x, then along y, it is the longest over the
// whole square of tiles, since the longest of a set is the longest of its rows' longest.
// Reads past the border clamp to the edge tile, which is already among the candidates.
#include "motion_blur_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  int reach = mb_tile_reach();
  vec2 best = fx_fetch(tiles, pixel).xy;
  for (int i = 1; i <= reach; ++i) {
    best = mb_longer(best, fx_fetch(tiles, pixel - i * MB_DIR).xy);
    best = mb_longer(best, fx_fetch(tiles, pixel + i * MB_DIR).xy);
  }
  return vec4(best, 0.0, 0.0);
}
