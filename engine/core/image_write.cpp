// PNG and Radiance HDR writers through stb_image_write, encoding to memory so that I/O errors
// are ours to report.
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/core/image.h"
#include "engine/core/image_file.h"
#include "engine/core/srgb.h"

namespace fx {

namespace {

using detail::fileError;

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* p = static_cast<const unsigned char*>(data);
  out->insert(out->end(), p, p + size);
}

// [0,1]-clamped (NaN -> 0), optionally sRGB-encoded, rounded to nearest.
uint8_t toByte(float v, bool encodeSrgb) {
  double d = std::isnan(v) ? 0.0 : std::clamp(double(v), 0.0, 1.0);
  if (encodeSrgb) d = std::clamp(linearToSrgb(d), 0.0, 1.0);
  return uint8_t(std::floor(d * 255.0 + 0.5));
}

}  // namespace

Status savePng(const std::string& path, int width, int height, const uint8_t* rgba8, bool flipY) {
  if (Status s = detail::checkImageSize(path, width, height); !s) return s;
  if (!rgba8) return fileError(path, "no pixels to write");
  const size_t stride = size_t(width) * 4;
  std::vector<uint8_t> rows;
  const uint8_t* data = rgba8;
  if (flipY) {
    rows.resize(stride * size_t(height));
    for (int y = 0; y < height; ++y)
      std::memcpy(&rows[size_t(y) * stride], rgba8 + size_t(height - 1 - y) * stride, stride);
    data = rows.data();
  }
  std::vector<unsigned char> bytes;
  if (!stbi_write_png_to_func(appendBytes, &bytes, width, height, 4, data, int(stride)))
    return fileError(path, "PNG encoding failed");
  return detail::writeBinaryFile(path, bytes);
}

Status savePng(const std::string& path, const Image& image, bool encodeSrgb) {
  if (Status s = detail::checkImage(path, image); !s) return s;
  std::vector<uint8_t> px(image.rgba.size());
  for (size_t i = 0; i < px.size(); ++i) px[i] = toByte(image.rgba[i], encodeSrgb && i % 4 != 3);
  return savePng(path, image.width, image.height, px.data(), false);
}

Status saveHdr(const std::string& path, const Image& image) {
  if (Status s = detail::checkImage(path, image); !s) return s;
  // RGBE stores no sign, and an exponent past 127 wraps in stb's encoder: keep to (0, 1e38].
  std::vector<float> rgb(size_t(image.width) * size_t(image.height) * 3);
  for (size_t i = 0, n = rgb.size() / 3; i < n; ++i)
    for (size_t c = 0; c < 3; ++c) {
      const float v = image.rgba[i * 4 + c];
      rgb[i * 3 + c] = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1e38f);
    }
  std::vector<unsigned char> bytes;
  if (!stbi_write_hdr_to_func(appendBytes, &bytes, image.width, image.height, 3, rgb.data()))
    return fileError(path, "HDR encoding failed");
  return detail::writeBinaryFile(path, bytes);
}

}  // namespace fx
