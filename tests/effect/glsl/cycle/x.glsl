// x includes y, which includes x
#include "y.glsl"
