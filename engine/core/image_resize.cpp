#include "engine/core/image_resize.h"

namespace fx {

Image resizeBilinear(const Image& src, int width, int height) {
  return resampleBilinear(src.width, src.height, width, height,
                          [&](int x, int y) { return src.pixel(x, y); });
}

}  // namespace fx
