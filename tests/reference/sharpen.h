// Double-precision CPU reference of the sharpen effect (effects/sharpen): the unsharp mask on
// gaussian_blur's reference blur (tests/reference/blur.h, the same kernel the effect borrows) and
// the contrast-adaptive sharpen.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "tests/reference/blur.h"

namespace fx::ref {

// Unsharp mask: x + amount (x - blur(x)) per colour channel, at least min(x, 0); alpha and
// pixels whose value or blur is not finite are kept. fp16: gaussian_blur's rgba16f store after
// its horizontal pass, and the vertical pass's store before the combine reads it.
inline ImageD unsharpMask(const ImageD& in, double sigma, double amount, bool fp16 = false) {
  const ImageD blur = store(gaussianBlur(in, sigma, fp16), fp16);
  ImageD out = in;
  if (amount == 0.0) return out;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = in.at(x, y, c), b = blur.at(x, y, c);
        if (std::isfinite(v) && std::isfinite(b))
          out.at(x, y, c) = std::max(v + amount * (v - b), std::min(v, 0.0));
      }
  return out;
}

// Contrast-adaptive sharpen: per channel, amp = sqrt(min / max) of the 3x3 neighbourhood (0 when
// max <= 0), w = -amp * min(amount, 1) / 5, result (c + w * cross) / (1 + 4 w) over the 4-neighbour
// cross, at least min(c, 0); non-finite neighbours count as the centre, non-finite centres and
// alpha are kept.
inline ImageD casSharpen(const ImageD& in, double amount) {
  ImageD out = in;
  if (amount == 0.0) return out;
  const double sharp = std::min(amount, 1.0);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double centre = in.at(x, y, c);
        if (!std::isfinite(centre)) continue;
        double mn = centre, mx = centre, cross = 0.0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            double v = in.clamped(x + dx, y + dy, c);
            if (!std::isfinite(v)) v = centre;
            mn = std::min(mn, v);
            mx = std::max(mx, v);
            if (std::abs(dx) + std::abs(dy) == 1) cross += v;
          }
        const double amp = mx > 0.0 ? std::sqrt(std::clamp(mn / mx, 0.0, 1.0)) : 0.0;
        const double w = -0.2 * amp * sharp;
        out.at(x, y, c) = std::max((centre + w * cross) / (1.0 + 4.0 * w), std::min(centre, 0.0));
      }
  return out;
}

}  // namespace fx::ref
