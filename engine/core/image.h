// Images on the CPU and their files: PNG (8/16-bit) and Radiance .hdr through stb_image, PFM
// with our own reader. Every failure is an fx::Error naming the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace fx {

// Always 4 float channels (RGBA), rows stored TOP row first, the order of PNG and HDR files
// (PFM files are bottom-to-top; the reader and writer flip). OpenGL's first row is the BOTTOM
// one, so a GL upload must flip the rows (or flip the texture coordinate) and a readback for
// savePng(..., flipY = true) undoes it.
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;  // width * height * 4, row-major, top row first

  [[nodiscard]] float* pixel(int x, int y) {
    return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
  }
  [[nodiscard]] const float* pixel(int x, int y) const {
    return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
  }
};

// How stored values become floats.
enum class ColorSpace : uint8_t {
  raw,             // as stored: PNG /255 or /65535, HDR and PFM floats unchanged
  srgb_to_linear,  // PNG colour channels through the exact sRGB EOTF (alpha stays raw);
                   // HDR and PFM are linear already, so it changes nothing for them
};

// The largest width or height any reader or writer accepts.
inline constexpr int kMaxImageSide = 16384;

// A size to resample to while decoding; {0, 0} keeps the stored size.
struct ImageSize {
  int width = 0, height = 0;
};

// Loads .png, .hdr or .pfm (chosen by the extension, case-insensitive; the file's signature
// must match it). Channels become RGBA: grey is replicated, a missing alpha is 1.
// With `resampleTo`, the result is resampled as resizeBilinear would resample the stored-size
// image (the same floats), but a PNG's samples are converted only at the new size: a large
// file costs its decoded integers and the result, not floats at its own size.
[[nodiscard]] Result<Image> loadImage(const std::string& path, ColorSpace cs,
                                      ImageSize resampleTo = {});

// The bytes of a .png, .hdr or .pfm file, decoded as loadImage decodes them (the format chosen
// by `path`'s extension, which only names the source otherwise).
[[nodiscard]] Result<Image> decodeImage(const std::vector<unsigned char>& bytes,
                                        const std::string& path, ColorSpace cs,
                                        ImageSize resampleTo = {});

// PFM from memory ("PF" RGB or "Pf" grey, endianness from the scale's sign); `path` only names
// the source in errors. loadImage uses it for .pfm files.
[[nodiscard]] Result<Image> parsePfm(const std::vector<unsigned char>& bytes,
                                     const std::string& path);

// Writes an RGBA8 PNG from width*height*4 bytes. flipY: the buffer's first row is the bottom
// one (a glReadPixels result), so the rows are written in reverse.
[[nodiscard]] Status savePng(const std::string& path, int width, int height, const uint8_t* rgba8,
                             bool flipY);

// Writes an RGBA8 PNG: each channel clamped to [0,1] (NaN -> 0), the colour channels optionally
// through the exact sRGB OETF (alpha never), then round(v * 255) to nearest.
[[nodiscard]] Status savePng(const std::string& path, const Image& image, bool encodeSrgb);

// Writes a Radiance RGBE .hdr (RGB; alpha dropped). RGBE holds no negatives, so negatives and
// NaN become 0 and values are clamped to 1e38. Precision: each channel is truncated to 8 bits
// relative to the pixel's largest channel, so |out - in| < max(r,g,b) / 128.
[[nodiscard]] Status saveHdr(const std::string& path, const Image& image);

// Writes a colour PFM ("PF"): exact fp32 RGB (alpha dropped), little-endian (scale -1),
// rows bottom to top as the format requires. Any float, NaN and Inf included, round-trips.
[[nodiscard]] Status savePfm(const std::string& path, const Image& image);

}  // namespace fx
