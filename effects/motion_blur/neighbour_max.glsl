// One axis (MB_DIR) of the neighbour max: the longest half-vector among the tiles within
// mb_tile_reach() tiles along that axis. Run along x, then along y, it is the longest over the
// whole square of tiles, since the longest of a set is the longest of its rows' longest. The
// shortest length (b) is carried the same way.
// Reads past the border clamp to the edge tile, which is already among the candidates.
#include "motion_blur_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  int reach = mb_tile_reach();
  vec4 t = fx_fetch(tiles, pixel);
  vec2 best = t.xy;
  float shortest = t.z;
  for (int i = 1; i <= reach; ++i) {
    vec4 a = fx_fetch(tiles, pixel - i * MB_DIR), b = fx_fetch(tiles, pixel + i * MB_DIR);
    best = mb_longer(mb_longer(best, a.xy), b.xy);
    shortest = min(shortest, min(a.z, b.z));
  }
  return vec4(best, shortest, 0.0);
}
