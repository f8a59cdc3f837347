// Multiplies the channels SCALE_CHANNELS of `src` by `gain` (scale_helper.glsl).
#include "scale_helper.glsl"

vec4 effect(vec2 uv, ivec2 pixel) { return scaled(fx_fetch(src, pixel)); }
