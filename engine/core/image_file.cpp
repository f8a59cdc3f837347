#include "engine/core/image_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace fx::detail {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// Files past this are refused before reading: no image we accept can be larger (16384^2 RGB
// fp32 is 3 GiB; a PNG or HDR of that size is far smaller), and it bounds memory on hostile input.
constexpr long long kMaxFileBytes = 4LL << 30;

}  // namespace

Error fileError(const std::string& path, std::string message) {
  return makeError(SourceLoc{path, 0, 0}, std::move(message));
}

Result<std::vector<unsigned char>> readBinaryFile(const std::string& path, const char* what) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) return fileError(path, std::string("cannot open ") + what + ": " + std::strerror(errno));
  if (std::fseek(f.get(), 0, SEEK_END) != 0) return fileError(path, "cannot seek in file");
  const long long size = std::ftell(f.get());
  if (size < 0) return fileError(path, "cannot read file (not a regular file?)");
  if (size > kMaxFileBytes) return fileError(path, "file is too large to be an image");
  std::rewind(f.get());
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  if (!bytes.empty() && std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
    return fileError(path, "cannot read file");
  return bytes;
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
