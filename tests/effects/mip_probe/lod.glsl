// At a texel centre of level 2, trilinear filtering returns that texel exactly.
vec4 effect(vec2 uv, ivec2 pixel) { return fx_sample_lod(src, uv, 2.0); }
