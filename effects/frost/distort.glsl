#include "../common/sampling.glsl"

// The noise is 8-bit data that the engine uploads as rgba16f, which rounds k / 255 (fp16 has 11
// significant bits); rounding back to the nearest k / 255 makes the value identical on every GPU
// and in the CPU reference, whatever rounding the upload used.
vec4 noiseTexel(ivec2 p) { return floor(fx_fetch_repeat(noise, p) * 255.0 + 0.5) / 255.0; }

vec4 effect(vec2 uv, ivec2 pixel) {
  // Noise coordinate s = (p + 0.5) * F / 256 - 0.5 in 1/512ths of a texel, F = frequency * 256
  // rounded: integers only, so no fp32 rounding near large coordinates.
  int f256 = int(floor(frequency * 256.0 + 0.5));
  ivec2 s = (2 * pixel + 1) * f256 - 256;
  ivec2 i0 = s >> 9;  // floor(s / 512): >> extends the sign
  vec2 t = vec2(s & 511) / 512.0;
  vec4 a = noiseTexel(i0), b = noiseTexel(i0 + ivec2(1, 0));
  vec4 c = noiseTexel(i0 + ivec2(0, 1)), d = noiseTexel(i0 + ivec2(1, 1));
  vec2 n = mix(mix(a, b, t.x), mix(c, d, t.x), t.y).rg;
  // Offset in pixels; its whole part goes into the texel index so the bilinear weight keeps
  // fp32 precision far from the origin.
  vec2 offset = (n * 2.0 - 1.0) * amount;
  vec2 whole = floor(offset);
  return fx_bilinear_clamp(src, pixel + ivec2(whole), offset - whole);
}
