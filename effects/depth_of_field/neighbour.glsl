// Near-field dilation, step 2 (Jimenez 2014, "neighbourhood max"): the largest tile value of the
// 3x3 tiles around this one. A tile is at least the largest CoC wide (kDofTile), so every near
// pixel whose disc reaches a pixel of this tile lies in one of them.
// Output: r the near gather radius of the tile in half-resolution pixels.
vec4 effect(vec2 uv, ivec2 pixel) {
  float near = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) near = max(near, fx_fetch(src, pixel + ivec2(x, y)).r);
  return vec4(near, 0.0, 0.0, 1.0);
}
