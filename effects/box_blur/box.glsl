#include "../common/blur.glsl"

// Iteration i blurs iteration i-1's result (the effect input for i = 0).
vec4 effect(vec2 uv, ivec2 pixel) { return fx_box_mean(src, pixel, radius); }
