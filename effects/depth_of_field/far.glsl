// The far field (Jimenez 2014, "background"): a bokeh disc of this pixel's own far CoC, gathered
// on rings. A sample counts as far as its own disc reaches this pixel (dof_coverage of the
// smaller of its far CoC and this pixel's at its distance, Jimenez's background comparison, so a
// more blurred background does not smear over a less blurred one), weighted by 1 / (its disc's area) as a scattered disc would be: pixels in
// focus or in front (far CoC 0) do not reach past themselves, so a sharp foreground does not
// bleed into the blurred background beside it. A pixel whose far CoC is under half a pixel keeps
// its own colour.
// Output: rgb the far layer's colour, a 1.
#include "dof_common.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 centre = fx_fetch(src, pixel);
  float radius = max(centre.a, 0.0);
  if (radius < 0.5) return vec4(centre.rgb, 1.0);
  int rings = dof_rings();
  vec3 sum = centre.rgb / max(radius * radius, 1.0);
  float weight = 1.0 / max(radius * radius, 1.0);
  for (int k = 1; k <= rings; ++k) {
    vec2 dir, turn;
    dof_ring(k, rings, dir, turn);
    float dist = radius * float(k) / (float(rings) + 0.5);
    for (int j = 0; j < 8 * k; ++j, dir = dof_turn(dir, turn)) {
      vec4 s = fx_fetch(src, pixel + ivec2(round(dir * radius)));
      float r = max(s.a, 0.0);
      // Jimenez's background comparison: the smaller of the two CoCs against the distance.
      float w = dof_coverage(min(r, radius), dist) / max(r * r, 1.0);
      sum += w * s.rgb;
      weight += w;
    }
  }
  return vec4(sum / weight, 1.0);
}
