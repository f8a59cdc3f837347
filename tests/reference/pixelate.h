// Double-precision CPU reference of effects/pixelate: every pixel becomes the mean of its
// pixel_size x pixel_size block, blocks anchored at the image's top-left pixel (image order),
// clipped at the right and bottom edges.
#pragma once

#include <algorithm>

#include "tests/reference/blur.h"

namespace fx::ref {

// Every pixel becomes the mean of its block of `size` pixels along x (`alongX`) or along y,
// blocks anchored at 0 and clipped at the far edge, summed in order.
inline ImageD blockMeans(const ImageD& in, int size, bool alongX) {
  ImageD out(in.width, in.height);
  const int n = alongX ? in.width : in.height;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const int i = alongX ? x : y;
      const int i0 = i / size * size, i1 = std::min(i0 + size, n);
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        for (int k = i0; k < i1; ++k) s += alongX ? in.at(k, y, c) : in.at(x, k, c);
        out.at(x, y, c) = s / (i1 - i0);
      }
    }
  return out;
}

// fp16: the row-mean pass stores rgba16f before the column pass averages it.
inline ImageD pixelate(const ImageD& in, int size, bool fp16 = false) {
  return blockMeans(store(blockMeans(in, size, true), fp16), size, false);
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
