// The post-filter of Jimenez 2014: a 3x3 median of a half-resolution layer, per channel. A gather
// of a few dozen samples over a disc much wider than their spacing hits a small bright detail
// with only some samples, leaving isolated dots on rings around it; the median removes them and
// leaves straight edges and smooth ramps alone (along a monotone profile the median of a 3x3
// block is its centre).
// The median of 9 is the 5th largest: five passes of a bubble sort, each moving the largest of
// the values not yet placed to the end with component-wise min and max, place the five largest.
vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 v[9];
  for (int k = 0; k < 9; ++k) v[k] = fx_fetch(src, pixel + ivec2(k % 3 - 1, k / 3 - 1));
  for (int pass = 0; pass < 5; ++pass)
    for (int k = 0; k < 8 - pass; ++k) {
      vec4 lo = min(v[k], v[k + 1]);
      v[k + 1] = max(v[k], v[k + 1]);
      v[k] = lo;
    }
  return v[4];
}
