// CPU images to GL textures and back. fx::Image rows are top-first, GL's are bottom-first:
// every upload and readback here flips, so callers never do.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/image.h"
#include "engine/graph/format.h"

namespace fx::gl {

// A new immutable 2D texture of `format` holding `image` (levels > 1 builds mipmaps).
[[nodiscard]] uint32_t createTexture(const Image& image, graph::Format format, int levels = 1);
// Replaces the contents of a texture of the image's size.
void uploadImage(uint32_t texture, const Image& image);
// RGBA floats of a colour texture (level 0), top row first. Depth textures come back in R.
[[nodiscard]] Image readTexture(uint32_t texture, graph::Format format, int width, int height);
// RGBA8 bytes, bottom row first (as glReadPixels), for PNG output of an 8-bit target.
[[nodiscard]] std::vector<uint8_t> readTextureRgba8(uint32_t texture, int width, int height);

}  // namespace fx::gl
