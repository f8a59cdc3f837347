// The near field (Jimenez 2014, "foreground"): the blurred foreground that spreads over what lies
// behind it. The gather radius is the tile's dilated near CoC R (neighbour.glsl), so a sharp pixel
// beside a blurred foreground still gathers it. A sample counts as far as its own near disc (of
// radius n) reaches this pixel, weighted by 1 / max(n, 1)^2 as a scattered disc would be, and by
// how near it is (0 below a near CoC of half a full-resolution pixel, 1 from 1.5), so pixels in
// focus never become foreground. Each of the (2K + 1)^2 samples stands for the area
// pi R^2 / (2K + 1)^2, so the coverage (the near layer's alpha) is the sum of the weights times
// R^2 / (2K + 1)^2: 1 inside a uniform foreground, 1/2 on its straight edge, and the area of the
// discs that reach this pixel in general (capped at 1).
// Output: premultiplied: rgb the near colour times alpha, a alpha; 0 where no foreground reaches.
#include "dof_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  ivec2 tiles = ivec2(tile_size.xy);
  float radius = fx_fetch(tile, min(pixel / kDofTile, tiles - 1)).r;
  if (radius < 0.5) return vec4(0.0);
  int rings = dof_rings();
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int k = 0; k <= rings; ++k) {
    vec2 dir = vec2(0.0), turn = vec2(1.0, 0.0);
    if (k > 0) dof_ring(k, rings, dir, turn);
    float dist = radius * float(k) / (float(rings) + 0.5);
    for (int j = 0; j < max(8 * k, 1); ++j, dir = dof_turn(dir, turn)) {
      vec4 s = fx_fetch(src, pixel + ivec2(round(dir * radius)));
      float n = max(-s.a, 0.0);
      float nearness = clamp(2.0 * n - 0.5, 0.0, 1.0);
      float w = nearness * dof_coverage(n, dist) / max(n * n, 1.0);
      sum += w * s.rgb;
      weight += w;
    }
  }
  if (!(weight > 0.0)) return vec4(0.0);
  float samples = float((2 * rings + 1) * (2 * rings + 1));
  float alpha = min(1.0, weight * radius * radius / samples);
  return vec4(sum / weight * alpha, alpha);
}
