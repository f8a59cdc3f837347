// Vignette: darkens towards the edges, artistic (smoothstep) or optical (cos^4) falloff; the
// formulas are in effect.json's description and tests/reference/vignette.h mirrors them.

// The distance from the centre: 1 at the middle of the top and bottom edges.
float vignette_distance(vec2 uv) {
  vec2 p = 2.0 * uv - 1.0;
  if (aspect_correct) p.x *= fx_resolution.x / fx_resolution.y;
  return length(p);
}

// 1 at the centre, falling to 0 (artistic) or towards 0 (optical) at the edges.
float vignette_factor(float d) {
  if (falloff == FALLOFF_OPTICAL) {
    // cos^2(theta) = radius^2 / (radius^2 + d^2) for tan(theta) = d / radius, without the
    // division d / radius that radius 0 would make infinite. At the very centre with radius 0
    // the lens axis itself is lit: 0 / 0 is taken as 1.
    float r2 = radius * radius, q = r2 + d * d;
    float c2 = q > 0.0 ? r2 / q : 1.0;
    return c2 * c2;
  }
  // smoothstep(radius, radius + softness, d) written out: GLSL leaves smoothstep undefined when
  // its edges are equal, which softness 0 (a hard edge) would make them.
  float t = softness > 0.0 ? clamp((d - radius) / softness, 0.0, 1.0) : (d > radius ? 1.0 : 0.0);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  float k = 1.0 - strength * (1.0 - vignette_factor(vignette_distance(uv)));  // mix(1, v, s)
  // Fully dark means 0, even for +-Inf (Inf * 0 would be NaN).
  return vec4(k > 0.0 ? c.rgb * k : vec3(0.0), c.a);
}
