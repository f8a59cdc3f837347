// includes a file that is not there
#include "../common/nope.glsl"
vec4 effect(vec2 uv, ivec2 pixel) { return fx_sample(src, uv); }
