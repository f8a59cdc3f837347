// Ghosts and a halo (Chapman, "Pseudo Lens Flare", 2013) at quarter resolution from the bright
// pass: the image mirrored through the centre, sampled at `ghosts` points spaced
// ghost_dispersal of the way towards the centre, each faded by its distance from the centre;
// and a ring of radius halo_width around the centre, faded the same way. 0 when both are off.
float lens_fade(vec2 p, float power) {
  return pow(max(1.0 - length(vec2(0.5) - p) / 0.70710678, 0.0), power);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec3 sum = vec3(0.0);
  vec2 f = vec2(1.0) - uv;
  vec2 gv = (vec2(0.5) - f) * ghost_dispersal;
  for (int i = 0; i < ghosts; ++i) {
    vec2 p = fract(f + gv * float(i));
    sum += fx_sample(src, p).rgb * lens_fade(p, 10.0);
  }
  float gl = length(gv);
  if (halo > 0.0 && gl > 1e-6) {
    vec2 p = f + gv / gl * halo_width;
    sum += halo * fx_sample(src, p).rgb * lens_fade(fract(p), 5.0);
  }
  return vec4(sum, 0.0);
}
