// Shared by the motion_blur passes: the tile size and the longest-vector selection that the tile
// and neighbour passes reduce with. tests/reference/motion_blur.h mirrors all of it.
#ifndef FX_MOTION_BLUR_COMMON_GLSL
#define FX_MOTION_BLUR_COMMON_GLSL

// Tiles are 8x8 pixels whatever max_blur is: pass sizes cannot depend on a parameter, so the
// neighbour passes reach max_blur pixels by spanning ceil(max_blur / 8) tiles each way instead of
// making the tiles max_blur wide (docs/effects/motion_blur.md, "Method").
const int MB_TILE = 8;

// The longer of two half-vectors; on a tie the one already held, so that every pass and the
// reference choose the same vector.
vec2 mb_longer(vec2 held, vec2 v) { return dot(v, v) > dot(held, held) ? v : held; }

// How many tiles each way the neighbour max spans: every pixel within max_blur of any pixel of
// a tile lies in a tile at most this many tiles away.
int mb_tile_reach() { return (max_blur + MB_TILE - 1) / MB_TILE; }

#endif
