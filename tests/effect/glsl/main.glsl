// line 1 of main
#include "lib/a.glsl"
vec4 effect(vec2 uv, ivec2 pixel) {
  #include "lib/body.glsl"
}
