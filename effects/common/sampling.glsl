// Explicit texel math for filtered reads. Hardware bilinear filtering uses few fractional bits
// on some GPUs (docs/gl-notes.md: H100 ran 0.13% high), so effects that need a reference-exact
// result filter in the shader from texelFetch taps with fp32 weights.
#ifndef FX_COMMON_SAMPLING_GLSL
#define FX_COMMON_SAMPLING_GLSL

// Bilinear read between texel centres `base` and base + (1, 1), weights f in [0, 1), edges
// clamped like GL_CLAMP_TO_EDGE.
vec4 fx_bilinear_clamp(sampler2D s, ivec2 base, vec2 f) {
  vec4 a = fx_fetch(s, base), b = fx_fetch(s, base + ivec2(1, 0));
  vec4 c = fx_fetch(s, base + ivec2(0, 1)), d = fx_fetch(s, base + ivec2(1, 1));
  return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

// texelFetch with GL_REPEAT addressing. GLSL's % is undefined for negative operands, so p is
// first shifted by a whole number of periods to be non-negative.
vec4 fx_fetch_repeat(sampler2D s, ivec2 p) {
  ivec2 size = textureSize(s, 0);
  ivec2 q = p + size * (1 + max(-p, ivec2(0)) / size);
  return texelFetch(s, q % size, 0);
}

#endif
