// The reconstruction: `quality` samples along the neighbour max and the pixel's own blur, each
// weighted by whether its surface covers this pixel during the exposure. pk holds the pack
// pass's (half-vector, linear depth), near the neighbour max per 8x8 tile.
#include "../common/color.glsl"
#include "../common/noise.glsl"
#include "motion_blur_common.glsl"

int mb_samples() {
  if (quality == QUALITY_LOW) return 6;
  if (quality == QUALITY_HIGH) return 16;
  if (quality == QUALITY_ULTRA) return 32;
  return 10;
}

// The spread comparison (the cylinder of McGuire et al., soft-edged as in Jimenez): 1 where a
// blur of radius r reaches a sample at offset d, falling to 0 over half a pixel beyond it. Half a
// pixel, so that a still pixel (r = 0) takes only samples that land on itself (offsets below 0.5
// along the motion), and a still background stays exactly sharp.
float mb_reaches(float d, float r) { return clamp(1.0 + 2.0 * (r - d), 0.0, 1.0); }

// How much the sample at depth zy lies in front of the pixel at depth zx: 1/2 at equal depth,
// 1 (0) once it is nearer (farther) by half of depth_softness times the nearer depth.
float mb_in_front(float zx, float zy) {
  float scale = depth_softness * max(min(zx, zy), 1e-6);
  return clamp(0.5 + (zx - zy) / scale, 0.0, 1.0);
}

bool mb_finite(vec4 c) {
  return fx_is_finite(c.r) && fx_is_finite(c.g) && fx_is_finite(c.b) && fx_is_finite(c.a);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 cx = fx_fetch(src, pixel);
  ivec2 tile = min(pixel / MB_TILE, ivec2(near_size.xy) - 1);
  vec4 nb = fx_fetch(near, tile);
  vec2 vmax = nb.xy;
  float reach = length(vmax);
  // Nothing near moves by half a pixel or more each way: the pixel is its own blur, exactly.
  if (reach < 0.5 || !mb_finite(cx)) return cx;
  vec4 px = fx_fetch(pk, pixel);
  float rx = length(px.xy);
  // Half of the samples follow the pixel's own motion when it has one (Guertin et al.), scaled
  // to the same reach so that every sample covers the same offsets.
  vec2 vown = rx >= 0.5 ? px.xy * (reach / rx) : vmax;
  int n = mb_samples();
  float j = animated_noise ? fx_ign_frame(pixel, fx_frame) : fx_ign(vec2(pixel));
  vec2 centre = vec2(pixel) + 0.5;
  vec4 acc = vec4(0.0);
  // Every blur near is within half a pixel of the longest (a camera pan, say): each weight is 1
  // except, possibly, at offsets within half a pixel of the reach (a fast path as in Jimenez
  // 2014), so the colours are averaged without reading the pack.
  if (nb.z >= reach - 0.5) {
    for (int i = 0; i < n; ++i) {
      float t = -1.0 + 2.0 * (float(i) + j) / float(n);
      vec4 cy = fx_fetch(src, ivec2(floor(centre + t * ((i & 1) == 1 ? vown : vmax))));
      if (mb_finite(cy)) acc += cy - cx;
    }
    return cx + acc / float(n);
  }
  for (int i = 0; i < n; ++i) {
    // Sample i in the i-th of n equal strata of [-1, 1), all shifted by the same jitter.
    float t = -1.0 + 2.0 * (float(i) + j) / float(n);
    vec2 dir = (i & 1) == 1 ? vown : vmax;
    ivec2 y = ivec2(floor(centre + t * dir));
    vec4 cy = fx_fetch(src, y);
    if (!mb_finite(cy)) continue;
    vec4 py = fx_fetch(pk, y);
    float d = abs(t) * reach;
    float f = mb_in_front(px.z, py.z);
    float w = f * mb_reaches(d, length(py.xy)) + (1.0 - f) * mb_reaches(d, rx);
    acc += w * (cy - cx);
  }
  // Missing weight keeps the pixel's own colour: each sample stands for 1/n of the exposure.
  return cx + acc / float(n);
}
