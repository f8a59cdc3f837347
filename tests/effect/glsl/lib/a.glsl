// line 1 of a, included from main line 2
#include "b.glsl"
float a() { return b() * 2.0; }
