// The visibility, raised to `strength`, multiplies the colour (or is the output, for view = ao).
// At full resolution this pass also runs the vertical axis of the denoise; at half resolution
// (SSAO_HALF) it brings the denoised half-resolution result back with a depth-aware upsample.
// A non-finite colour passes through unchanged.
#include "../common/color.glsl"
#include "denoise.glsl"

#ifdef SSAO_HALF
#include "../common/camera.glsl"

// Half-resolution texel p holds the estimate of full-resolution pixel 2p, so an even pixel reads
// its own texel and an odd one lies halfway between two (in each axis). The up to four texels
// are weighted by those bilinear weights times the denoise's depth weight against this pixel's
// own depth, so occlusion does not cross a depth edge; when no texel has a depth like it (a
// thin object seen only at odd pixels) the nearest texel stands in. The sky is unoccluded.
float ssao_visibility(ivec2 pixel) {
  float d = fx_fetch(depth, pixel).r;
  if (fx_is_sky(d)) return 1.0;
  float zc = min(fx_linear_depth(d), SSAO_MAX_DEPTH);
  ivec2 last = ivec2(ao_size.xy) - 1;
  ivec2 p0 = min(pixel / 2, last), p1 = min(p0 + 1, last);
  vec2 f = vec2((pixel.x & 1) == 1 && p1.x > p0.x ? 0.5 : 0.0,
                (pixel.y & 1) == 1 && p1.y > p0.y ? 0.5 : 0.0);
  float sum = 0.0, wsum = 0.0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      float b = (i == 0 ? 1.0 - f.x : f.x) * (j == 0 ? 1.0 - f.y : f.y);
      if (b == 0.0) continue;
      vec2 t = fx_fetch(ao, ivec2(i == 0 ? p0.x : p1.x, j == 0 ? p0.y : p1.y)).rg;
      float w = b * ssao_depth_weight(zc, t.y);
      sum += w * t.x;
      wsum += w;
    }
  return wsum > 1e-3 ? sum / wsum : fx_fetch(ao, p0).x;
}
#else
float ssao_visibility(ivec2 pixel) { return ssao_denoise(ao, pixel, ivec2(0, 1)).x; }
#endif

vec4 effect(vec2 uv, ivec2 pixel) {
  float vis = ssao_visibility(pixel);
  float a = strength == 0.0 ? 1.0 : pow(clamp(vis, 0.0, 1.0), strength);
  if (view == VIEW_AO) return vec4(vec3(a), 1.0);
  vec4 c = fx_fetch(color, pixel);
  if (!fx_is_finite(c.r) || !fx_is_finite(c.g) || !fx_is_finite(c.b)) return c;
  return vec4(c.rgb * a, c.a);
}
