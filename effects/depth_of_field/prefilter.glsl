// Half-resolution colour and CoC (Jimenez 2014, "prefilter"): pixel q covers the 2x2 block at 2q
// of the input (odd sizes drop the last row/column, like GL mipmaps). The CoC kept is the one of
// largest magnitude in the block, with its sign, so a blurred pixel is not lost to sharp ones
// beside it; the colours are averaged with weights |CoC| + 1e-3, so sharp texels barely bleed
// into the blurred layers (a block all in focus gets the plain mean).
// Output: rgb the colour, a the signed CoC in half-resolution pixels.
#include "dof_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  const ivec2 kBlock[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
  vec3 sum = vec3(0.0);
  float weight = 0.0, coc = 0.0;
  for (int k = 0; k < 4; ++k) {
    ivec2 p = 2 * pixel + kBlock[k];
    float c = dof_coc(fx_fetch(depth, p).r, fx_resolution.y, color_size.y);
    float w = abs(c) + 1e-3;
    sum += w * dof_sanitize(fx_fetch(color, p).rgb);
    weight += w;
    if (abs(c) > abs(coc)) coc = c;
  }
  return vec4(sum / weight, coc);
}
