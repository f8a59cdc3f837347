// Blur kernels shared by box_blur and frost. Integer taps through fx_fetch (clamp-to-edge: a
// read outside the image repeats its border pixel), so the CPU references are exact.
#ifndef FX_COMMON_BLUR_GLSL
#define FX_COMMON_BLUR_GLSL

// Mean of the (2r+1) x (2r+1) box centred on `pixel`; r = 0 is a plain fetch. One body for the
// sampler and, in a tiled pass (docs/compiler.md, "Shared-memory tiling"), for the tile.
#define FX_BOX_MEAN_BODY                                                         \
  vec4 sum = vec4(0.0);                                                          \
  for (int dy = -r; dy <= r; ++dy)                                               \
    for (int dx = -r; dx <= r; ++dx) sum += fx_fetch(s, pixel + ivec2(dx, dy)); \
  return sum / float((2 * r + 1) * (2 * r + 1));

vec4 fx_box_mean(sampler2D s, ivec2 pixel, int r) { FX_BOX_MEAN_BODY }
#ifdef FX_TILED
vec4 fx_box_mean(fx_tile_t s, ivec2 pixel, int r) { FX_BOX_MEAN_BODY }
#endif

#endif
