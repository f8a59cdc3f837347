// Mean over this pixel's block along one axis (PIXELATE_AXIS 0: x, 1: y). Blocks start at the
// image's top-left corner as it is viewed; GL rows count from the bottom, so y is flipped to
// find the block and back to read it.
vec4 effect(vec2 uv, ivec2 pixel) {
  int size = textureSize(src, 0)[PIXELATE_AXIS];
  int p = pixel[PIXELATE_AXIS];
#if PIXELATE_AXIS == 1
  p = size - 1 - p;
#endif
  int first = p / pixel_size * pixel_size;
  int last = min(first + pixel_size, size) - 1;
  vec4 sum = vec4(0.0);
  for (int k = first; k <= last; ++k) {
    ivec2 q = pixel;
#if PIXELATE_AXIS == 1
    q.y = size - 1 - k;
#else
    q.x = k;
#endif
    sum += texelFetch(src, q, 0);
  }
  return sum / float(last - first + 1);
}
