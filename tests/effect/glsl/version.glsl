// the engine injects #version, so a shader must not
 #version 450 core
vec4 effect(vec2 uv, ivec2 pixel) { return vec4(0.0); }
