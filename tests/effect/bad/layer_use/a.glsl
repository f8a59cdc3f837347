vec4 effect(vec2 uv, ivec2 pixel) { return fx_sample(src, uv); }
