// CRLF line endings
#include "lib/b.glsl"
float crlf() { return b(); }
