#include <lib/a.glsl>
