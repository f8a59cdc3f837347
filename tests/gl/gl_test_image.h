// Test images made texel by texel: `generate(x, y, rgba)` fills each pixel (image order, top
// row first), so a test states only the values it wants.
#pragma once

#include "engine/core/image.h"

namespace fx::test {

template <class Generate>
Image generatedImage(int w, int h, Generate generate) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) generate(x, y, img.pixel(x, y));
  return img;
}

}  // namespace fx::test
