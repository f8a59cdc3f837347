// See effect.json: the noise helpers, written so that every bit can be compared.
#include "../../../effects/common/noise.glsl"

// A 32-bit value as two floats holding its low and high 16 bits (both exact in fp32).
vec2 halves(uint h) { return vec2(float(h & 0xffffu), float(h >> 16u)); }

vec4 effect(vec2 uv, ivec2 pixel) {
  uint x = uint(pixel.x), y = uint(pixel.y), s = uint(stream);
  if (what == WHAT_PCG) return vec4(halves(fx_pcg(x + 65536u * y)), halves(fx_frame_seed()));
  if (what == WHAT_PCG3D) {
    uvec3 h = fx_pcg3d(uvec3(x, y, s));
    return vec4(halves(h[lane % 3]), halves(h[(lane + 1) % 3]));
  }
  if (what == WHAT_PCG4D) {
    uvec4 h = fx_pcg4d(uvec4(x, y, uint(fx_frame), s));
    return vec4(halves(h[lane]), halves(h[(lane + 1) % 4]));
  }
  if (what == WHAT_WHITE) return fx_white_noise_frame(pixel, s);
  return vec4(fx_ign(vec2(pixel)), fx_ign_frame(pixel, fx_frame), 0.0, 0.0);
}
