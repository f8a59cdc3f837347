// one includes two
#include "two.glsl"
