#ifndef FX_BLOOM_COMMON_GLSL
#define FX_BLOOM_COMMON_GLSL

// The largest finite fp16 value: bloom levels are rgba16f, and a level that overflowed to Inf
// would spread Inf (and Inf - Inf = NaN) over the whole pyramid.
const float kBloomMax = 65504.0;

// Non-finite -> 0, everything else clamped to [0, kBloomMax]. Tested on the bits: compilers may
// assume floats are finite and fold isnan()/isinf() away.
vec3 bloom_sanitize(vec3 c) {
  uvec3 exponent = floatBitsToUint(c) & 0x7f800000u;
  bvec3 finite = notEqual(exponent, uvec3(0x7f800000u));
  return mix(vec3(0.0), clamp(c, 0.0, kBloomMax), finite);
}

float bloom_luma(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }  // Rec. 709

#endif
