#include "lib/b.glsl"
#include "lib/b.glsl"
