// Images: our own tinygltf image callback (stb_image from fx_core, size limits before decoding,
// 16-bit kept), then conversion to fx::Image with each image marked colour or data by the
// material slots that sample it.
#include <stb/stb_image.h>

#include <cstring>
#include <memory>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

struct StbFree {
  void operator()(void* p) const { stbi_image_free(p); }
};

bool fail(void* userData, std::string* err, int index, const std::string& why) {
  if (userData) static_cast<ImageDecoding*>(userData)->failures.push_back({index, why});
  if (err) *err += "image " + std::to_string(index) + ": " + why + "\n";
  return false;
}

std::string imageName(const tinygltf::Image& im, size_t i) {
  if (!im.uri.empty() && im.uri.rfind("data:", 0) != 0) return im.uri;
  if (im.bufferView >= 0) return "bufferView " + std::to_string(im.bufferView);
  return im.uri.empty() ? "image " + std::to_string(i) : "data:";
}

}  // namespace

bool decodeImage(tinygltf::Image* image, int index, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void* userData) {
  const bool decode = userData == nullptr || static_cast<const ImageDecoding*>(userData)->decode;
  int w = 0, h = 0, comp = 0;
  if (size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
    const char* why = stbi_failure_reason();
    return fail(userData, err, index, std::string("cannot be decoded: ") + (why ? why : "no data"));
  }
  if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide ||
      size_t(w) * size_t(h) > kMaxImagePixels) {
    return fail(userData, err, index,
                "is " + std::to_string(w) + "x" + std::to_string(h) + ", above the limit of " +
                    std::to_string(kMaxImageSide) + " per side or " +
                    std::to_string(kMaxImagePixels) + " pixels");
  }
  if (auto* state = static_cast<ImageDecoding*>(userData)) {
    state->pixels += size_t(w) * size_t(h);
    if (state->pixels > kMaxTotalImagePixels)
      return fail(userData, err, index,
                  "takes the file's images above the limit of " +
                      std::to_string(kMaxTotalImagePixels) + " pixels in all");
  }
  const bool is16 = stbi_is_16_bit_from_memory(bytes, size) != 0;
  image->width = w;
  image->height = h;
  image->component = 4;
  image->bits = is16 ? 16 : 8;
  image->pixel_type =
      is16 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.clear();
  if (!decode) return true;
  int dw = 0, dh = 0, dc = 0;
  std::unique_ptr<void, StbFree> px(
      is16 ? static_cast<void*>(stbi_load_16_from_memory(bytes, size, &dw, &dh, &dc, 4))
           : static_cast<void*>(stbi_load_from_memory(bytes, size, &dw, &dh, &dc, 4)));
  if (!px || dw != w || dh != h) {
    const char* why = stbi_failure_reason();
    return fail(userData, err, index, std::string("cannot be decoded: ") + (why ? why : "unknown"));
  }
  const size_t n = size_t(w) * size_t(h) * 4 * (is16 ? 2 : 1);
  const auto* p = static_cast<const unsigned char*>(px.get());
  image->image.assign(p, p + n);
  return true;
}

Status convertImages(const Context& ctx, Scene& scene) {
  const tinygltf::Model& m = *ctx.model;
  scene.images.resize(m.images.size());
  for (size_t i = 0; i < m.images.size(); ++i) {
    const tinygltf::Image& in = m.images[i];
    TextureImage& out = scene.images[i];
    out.name = in.name;
    out.uri = imageName(in, i);
    // tinygltf only warns when an external image is missing; for us it is an error.
    if (in.width <= 0 || in.height <= 0)
      return ctx.error(ErrorId::gltf_image_invalid, ptr("images", i),
                       "image " + std::to_string(i) + " ('" + out.uri + "') could not be loaded");
    out.bits = in.bits == 16 ? 16 : 8;
    out.pixels.width = in.width;
    out.pixels.height = in.height;
    if (!ctx.options.decodeImages) continue;
    const size_t count = size_t(in.width) * size_t(in.height) * 4;
    const size_t bytesPer = out.bits == 16 ? 2 : 1;
    if (in.image.size() != count * bytesPer)
      return ctx.error(ErrorId::gltf_image_invalid, ptr("images", i),
                       "image " + std::to_string(i) + " ('" + out.uri + "') has no decoded pixels");
    out.pixels.rgba.resize(count);
    if (out.bits == 16) {
      for (size_t k = 0; k < count; ++k) {
        uint16_t v = 0;  // stb_image's 16-bit output is in host order
        std::memcpy(&v, &in.image[2 * k], 2);
        out.pixels.rgba[k] = float(v) / 65535.0f;
      }
    } else {
      for (size_t k = 0; k < count; ++k) out.pixels.rgba[k] = float(in.image[k]) / 255.0f;
    }
  }
  return Ok{};
}

}  // namespace fx::scene::detail
