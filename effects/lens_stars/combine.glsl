// out = input + intensity / streaks * stars + ghost_intensity * flare, alpha kept. The stars
// (and ghosts) are bilinear upsamples of half- (quarter-) resolution images: summed over the
// full-resolution pixels they keep the energy of the small image times the area ratio, so the
// streaks add intensity times the bright pass's energy. The input passes through untouched,
// even a NaN pixel, as in bloom.
vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  vec3 add = (intensity / float(streaks)) * fx_sample(stars, uv).rgb;
  if (ghosts > 0 || halo > 0.0) add += ghost_intensity * fx_sample(flare, uv).rgb;
  return vec4(c.rgb + add, c.a);
}
