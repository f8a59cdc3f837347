#include "../common/blur.glsl"

vec4 effect(vec2 uv, ivec2 pixel) { return fx_box_mean(src, pixel, blur); }
