// loadImage: picks the reader by extension, decodes PNG and Radiance HDR through stb_image
// (from memory, so every failure names the file), PFM through pfm.cpp.
#include <stb/stb_image.h>

#include <cctype>
#include <climits>
#include <cstring>
#include <memory>

#include "engine/core/error_text.h"
#include "engine/core/image.h"
#include "engine/core/image_file.h"
#include "engine/core/image_resize.h"
#include "engine/core/srgb.h"

namespace fx {

namespace {

using detail::fileError;

struct StbFree {
  void operator()(void* p) const { stbi_image_free(p); }
};

std::string lowerExtension(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool startsWith(const std::vector<unsigned char>& bytes, const char* prefix, size_t n) {
  return bytes.size() >= n && std::memcmp(bytes.data(), prefix, n) == 0;
}

std::string stbReason() {
  const char* r = stbi_failure_reason();
  return r ? r : "unknown reason";
}

// Size, channels and range checks before decoding, so a hostile header allocates nothing.
Status checkHeader(const std::string& path, const std::vector<unsigned char>& bytes,
                   const char* format) {
  if (bytes.size() > size_t(INT_MAX)) return fileError(path, "file is too large");
  int w = 0, h = 0, comp = 0;
  if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp))
    return fileError(path, std::string("corrupt ") + format + " file: " + stbReason());
  return detail::checkClaimedSize(path, format, w, h);
}

// A PNG's chunks, walked before stb_image sees the file: each chunk's length must fit in the
// file. stb_image grows its buffer for the image data to the length a chunk claims, so an 80-byte
// file whose IDAT claims 2^30 bytes made it allocate 2 GiB (fuzz_image, docs/reliability.md).
Status checkPngChunks(const std::string& path, const std::vector<unsigned char>& bytes) {
  size_t at = 8;  // after the signature
  while (at + 12 <= bytes.size()) {
    const uint32_t length = uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 |
                            uint32_t(bytes[at + 2]) << 8 | uint32_t(bytes[at + 3]);
    const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    if (length > bytes.size() - at - 12)
      return fileError(path, "corrupt PNG file: chunk " + quoteValue(type) + " at byte " +
                                 std::to_string(at) + " claims " + std::to_string(length) +
                                 " bytes, past the end of the file (" +
                                 std::to_string(bytes.size()) + " bytes)");
    if (type == "IEND") return Ok{};
    at += 12 + size_t(length);
  }
  return fileError(path, "corrupt PNG file: it ends before its IEND chunk");
}

bool resamples(ImageSize to, int w, int h) {
  return to.width > 0 && to.height > 0 && (to.width != w || to.height != h);
}

// Stored integers -> floats: value / maxValue, through the sRGB EOTF when asked (RGB only),
// converted at the stored size or, resampling, only the texels each output texel reads.
template <class T>
Image integersToImage(const T* px, int w, int h, double maxValue, ColorSpace cs, ImageSize to) {
  // One table entry per stored value: exact double maths, rounded once to float.
  std::vector<float> toFloat(size_t(maxValue) + 1), alpha(size_t(maxValue) + 1);
  for (size_t i = 0; i < toFloat.size(); ++i) {
    const double v = double(i) / maxValue;
    alpha[i] = float(v);
    toFloat[i] = float(cs == ColorSpace::srgb_to_linear ? srgbToLinear(v) : v);
  }
  if (resamples(to, w, h)) {
    float texel[4];
    return resampleBilinear(w, h, to.width, to.height, [&](int x, int y) {
      const T* s = px + (size_t(y) * size_t(w) + size_t(x)) * 4;
      for (int c = 0; c < 4; ++c) texel[c] = (c == 3 ? alpha : toFloat)[s[c]];
      return texel;
    });
  }
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = (i % 4 == 3 ? alpha : toFloat)[px[i]];
  return img;
}

Result<Image> decodePng(const std::string& path, const std::vector<unsigned char>& bytes,
                        ColorSpace cs, ImageSize to) {
  if (!startsWith(bytes, "\x89PNG\r\n\x1a\n", 8))
    return fileError(path, "not a PNG file (bad signature)");
  if (Status s = checkHeader(path, bytes, "PNG"); !s) return s.errors();
  if (Status s = checkPngChunks(path, bytes); !s) return s.errors();
  int w = 0, h = 0, comp = 0;
  const int len = int(bytes.size());
  // Four channels requested: stb expands grey to RGB and fills a missing alpha with the maximum.
  if (stbi_is_16_bit_from_memory(bytes.data(), len)) {
    std::unique_ptr<stbi_us, StbFree> px(
        stbi_load_16_from_memory(bytes.data(), len, &w, &h, &comp, 4));
    if (!px) return fileError(path, "corrupt PNG file: " + stbReason());
    return integersToImage(px.get(), w, h, 65535.0, cs, to);
  }
  std::unique_ptr<stbi_uc, StbFree> px(stbi_load_from_memory(bytes.data(), len, &w, &h, &comp, 4));
  if (!px) return fileError(path, "corrupt PNG file: " + stbReason());
  return integersToImage(px.get(), w, h, 255.0, cs, to);
}

Result<Image> decodeHdr(const std::string& path, const std::vector<unsigned char>& bytes) {
  if (Status s = detail::checkHdrStream(path, bytes); !s) return s.errors();
  if (bytes.size() > size_t(INT_MAX)) return fileError(path, "file is too large");
  int w = 0, h = 0, comp = 0;
  std::unique_ptr<float, StbFree> px(
      stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp, 4));
  if (!px) return fileError(path, "corrupt HDR file: " + stbReason());
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(px.get(), px.get() + size_t(w) * size_t(h) * 4);
  return img;
}

// The format named by the path's extension, or an error saying which formats there are.
Result<std::string> imageExtension(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext.empty())
    return fileError(path, "image file has no extension (expected .png, .hdr or .pfm)");
  if (ext != ".png" && ext != ".hdr" && ext != ".pfm")
    return fileError(path, "unsupported image format '" + ext + "' (expected .png, .hdr or .pfm)");
  return ext;
}

}  // namespace

Result<Image> decodeImage(const std::vector<unsigned char>& bytes, const std::string& path,
                          ColorSpace cs, ImageSize resampleTo) {
  const Result<std::string> ext = imageExtension(path);
  if (!ext) return ext.errors();
  if (ext.value() == ".png") return decodePng(path, bytes, cs, resampleTo);
  // HDR and PFM are floats as stored: their decoders allocate them at the stored size anyway.
  Result<Image> img = ext.value() == ".hdr" ? decodeHdr(path, bytes) : parsePfm(bytes, path);
  if (img && resamples(resampleTo, img->width, img->height))
    return resizeBilinear(img.value(), resampleTo.width, resampleTo.height);
  return img;
}

Result<Image> loadImage(const std::string& path, ColorSpace cs, ImageSize resampleTo) {
  if (const Result<std::string> ext = imageExtension(path); !ext) return ext.errors();
  auto bytes = detail::readBinaryFile(path, "image file");
  if (!bytes) return bytes.errors();
  return decodeImage(bytes.value(), path, cs, resampleTo);
}

}  // namespace fx
