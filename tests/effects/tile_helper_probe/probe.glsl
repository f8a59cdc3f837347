vec4 neighbour(sampler2D s, ivec2 p) { return fx_fetch(s, p + ivec2(1, 0)); }

// The sampler goes to neighbour(), which only takes a sampler2D.
vec4 effect(vec2 uv, ivec2 pixel) { return 0.5 * (fx_fetch(src, pixel) + neighbour(src, pixel)); }
