#include "engine/core/image_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "engine/core/error_ids.h"
#include "engine/core/file_read.h"
#include "engine/core/limits.h"

namespace fx::detail {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

Error fileError(const std::string& path, std::string message) {
  return makeError(SourceLoc{path, 0, 0}, std::move(message));
}

Result<std::vector<unsigned char>> readBinaryFile(const std::string& path, const char* what) {
  // Regular files only, up to the image limit: no image we accept can be larger (16384^2 RGB
  // fp32 is 3 GiB; a PNG or HDR of that size is far smaller).
  Result<std::string> text = readRegularFile(path, limits::kImageFileBytes, what);
  if (!text) return text.errors();
  return std::vector<unsigned char>(text->begin(), text->end());
}

Status checkClaimedSize(const std::string& path, const char* format, long width, long height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1)
    return fileError(path, std::string(format) + " image is " + size + ", outside 1.." +
                               std::to_string(kMaxImageSide) + " a side");
  if (width > limits::kImageSide || height > limits::kImageSide)
    return makeError(ErrorId::image_too_large, SourceLoc{path},
                     std::string(format) + " image is " + size + ", outside 1.." +
                         std::to_string(limits::kImageSide) + " a side");
  if (size_t(width) * size_t(height) > limits::kImagePixels)
    return makeError(ErrorId::image_too_large, SourceLoc{path},
                     std::string(format) + " image is " + size + ", " +
                         std::to_string(size_t(width) * size_t(height)) +
                         " pixels, above the limit of " + std::to_string(limits::kImagePixels));
  return Ok{};
}

Status writeBinaryFile(const std::string& path, const std::vector<unsigned char>& bytes) {
  FilePtr f(std::fopen(path.c_str(), "wb"));
  if (!f) return fileError(path, std::string("cannot create file: ") + std::strerror(errno));
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
    return fileError(path, std::string("cannot write file: ") + std::strerror(errno));
  if (std::fclose(f.release()) != 0)
    return fileError(path, std::string("cannot write file: ") + std::strerror(errno));
  return Ok{};
}

Status checkImageSize(const std::string& path, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    return fileError(path, "cannot write a " + std::to_string(width) + "x" +
                               std::to_string(height) + " image (each side must be 1.." +
                               std::to_string(kMaxImageSide) + ")");
  return Ok{};
}

Status checkImage(const std::string& path, const Image& image) {
  if (Status s = checkImageSize(path, image.width, image.height); !s) return s;
  if (image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
    return fileError(path, "image has " + std::to_string(image.rgba.size()) +
                               " floats, expected width * height * 4");
  return Ok{};
}

}  // namespace fx::detail
