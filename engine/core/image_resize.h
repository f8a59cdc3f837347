// Resampling on the CPU, for inputs whose size differs from the render size.
#pragma once

#include "engine/core/image.h"

namespace fx {

// Bilinear, sampling at texel centres with clamp-to-edge, as a GL linear sampler would.
[[nodiscard]] Image resizeBilinear(const Image& src, int width, int height);

}  // namespace fx
