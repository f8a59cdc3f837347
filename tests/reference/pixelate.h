// Double-precision CPU reference of effects/pixelate: every pixel becomes the mean of its
// pixel_size x pixel_size block, blocks anchored at the image's top-left pixel (image order),
// clipped at the right and bottom edges.
#pragma once

#include <algorithm>

#include "tests/reference/blur.h"

namespace fx::ref {

// fp16: the row-mean pass stores rgba16f before the column pass averages it.
inline ImageD pixelate(const ImageD& in, int size, bool fp16 = false) {
  ImageD rows(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const int x0 = x / size * size, x1 = std::min(x0 + size, in.width);
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        for (int k = x0; k < x1; ++k) s += in.at(k, y, c);
        rows.at(x, y, c) = s / (x1 - x0);
      }
    }
  rows = store(rows, fp16);
  ImageD out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const int y0 = y / size * size, y1 = std::min(y0 + size, in.height);
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        for (int k = y0; k < y1; ++k) s += rows.at(x, k, c);
        out.at(x, y, c) = s / (y1 - y0);
      }
    }
  return out;
}

// The same mean taken directly over the 2D block, to check the separable form against.
inline ImageD pixelateDirect(const ImageD& in, int size) {
  ImageD out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const int x0 = x / size * size, x1 = std::min(x0 + size, in.width);
      const int y0 = y / size * size, y1 = std::min(y0 + size, in.height);
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        for (int j = y0; j < y1; ++j)
          for (int i = x0; i < x1; ++i) s += in.at(i, j, c);
        out.at(x, y, c) = s / double((x1 - x0) * (y1 - y0));
      }
    }
  return out;
}

}  // namespace fx::ref
