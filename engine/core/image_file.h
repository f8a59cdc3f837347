// Whole-file binary reads and writes shared by the image readers and writers (internal).
#pragma once

#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/image.h"

namespace fx::detail {

[[nodiscard]] Result<std::vector<unsigned char>> readBinaryFile(const std::string& path,
                                                                const char* what);
[[nodiscard]] Status writeBinaryFile(const std::string& path,
                                     const std::vector<unsigned char>& bytes);

// An fx::Error that names `path` (no line or column: image files are binary).
[[nodiscard]] Error fileError(const std::string& path, std::string message);

// The size an image file's header claims, checked before anything is decoded or allocated:
// each side in 1..limits::kImageSide and at most limits::kImagePixels pixels (image_too_large).
// A 32 KB PNG can claim 16384x16384, which would decode to 4 GiB of floats.
[[nodiscard]] Status checkClaimedSize(const std::string& path, const char* format, long width,
                                      long height);

// Checks that an image's size is in range (and an Image's that it matches its pixel buffer),
// before writing it.
[[nodiscard]] Status checkImageSize(const std::string& path, int width, int height);
[[nodiscard]] Status checkImage(const std::string& path, const Image& image);

// Proves a Radiance HDR stream is complete and well formed before stb reads it (stb reads
// zeros past the end, and can loop forever on a truncated RLE scanline).
[[nodiscard]] Status checkHdrStream(const std::string& path,
                                    const std::vector<unsigned char>& bytes);

}  // namespace fx::detail
