// Reading a .gltf or .glb into bytes plus JSON text, with the GLB container checked first so a
// truncated or damaged file is reported as such (tinygltf only says "Invalid glTF binary").
#include <cstring>
#include <filesystem>

#include "engine/core/file_read.h"
#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

uint32_t readU32(const std::vector<unsigned char>& b, size_t at) {
  return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 |
         uint32_t(b[at + 3]) << 24;
}

Error fileError(ErrorId id, const std::string& path, std::string message) {
  return makeError(id, SourceLoc{path}, std::move(message));
}

constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

Status checkGlb(const std::string& path, Source& src) {
  const std::vector<unsigned char>& b = src.bytes;
  const size_t size = b.size();
  if (size < 12)
    return fileError(
        ErrorId::gltf_glb_invalid, path,
        "truncated GLB: " + std::to_string(size) + " bytes, less than the 12-byte header");
  const uint32_t version = readU32(b, 4);
  if (version != 2)
    return fileError(ErrorId::gltf_glb_invalid, path,
                     "GLB version " + std::to_string(version) + " is not supported; expected 2");
  const uint32_t length = readU32(b, 8);
  if (length > size)
    return fileError(ErrorId::gltf_glb_invalid, path,
                     "truncated GLB: the header says " + std::to_string(length) +
                         " bytes but the file has " + std::to_string(size));
  if (length < 20) return fileError(ErrorId::gltf_glb_invalid, path, "GLB has no JSON chunk");
  const uint64_t jsonLength = readU32(b, 12);
  if (readU32(b, 16) != kChunkJson)
    return fileError(ErrorId::gltf_glb_invalid, path, "GLB's first chunk is not JSON");
  if (20 + jsonLength > length)
    return fileError(ErrorId::gltf_glb_invalid, path,
                     "truncated GLB: the JSON chunk says " + std::to_string(jsonLength) +
                         " bytes but only " + std::to_string(length - 20) + " follow");
  const uint64_t binAt = 20 + ((jsonLength + 3) & ~uint64_t(3));
  if (binAt + 8 <= length) {
    const uint64_t binLength = readU32(b, size_t(binAt));
    if (readU32(b, size_t(binAt) + 4) != kChunkBin)
      return fileError(ErrorId::gltf_glb_invalid, path, "GLB's second chunk is not BIN");
    if (binAt + 8 + binLength > length)
      return fileError(ErrorId::gltf_glb_invalid, path,
                       "truncated GLB: the BIN chunk says " + std::to_string(binLength) +
                           " bytes but only " + std::to_string(length - binAt - 8) + " follow");
  }
  src.jsonText.assign(reinterpret_cast<const char*>(b.data()) + 20, size_t(jsonLength));
  src.bytes.resize(length);  // bytes after `length` are not part of the asset
  // The JSON chunk is padded with spaces; some writers pad with NULs, which JSON refuses.
  while (!src.jsonText.empty() && src.jsonText.back() == '\0') src.jsonText.pop_back();
  return Ok{};
}

}  // namespace

Result<Source> readSource(const std::string& path) {
  // Regular files only (a FIFO or a device would block or never end), at most the buffer limit.
  Result<std::string> bytes = readRegularFile(path, kMaxBufferBytes, "file");
  if (!bytes) return bytes.errors();
  Source src;
  src.bytes.assign(bytes->begin(), bytes->end());

  const bool glbMagic = src.bytes.size() >= 4 && std::memcmp(src.bytes.data(), "glTF", 4) == 0;
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool glbName = ext == ".glb" || ext == ".GLB";
  if (glbName && !glbMagic) {
    if (src.bytes.size() < 4)
      return fileError(ErrorId::gltf_glb_invalid, path,
                       "truncated GLB: " + std::to_string(src.bytes.size()) +
                           " bytes, less than the 12-byte header");
    return fileError(ErrorId::gltf_glb_invalid, path,
                     "not a GLB file: it does not start with 'glTF'");
  }
  if (glbMagic) {
    src.binary = true;
    if (Status s = checkGlb(path, src); !s) return s.errors();
  } else {
    src.jsonText.assign(src.bytes.begin(), src.bytes.end());
  }
  return src;
}

Error Context::error(ErrorId id, const std::string& pointer, std::string message) const {
  if (!doc) return makeError(id, SourceLoc{path}, std::move(message));
  return makeError(id, doc->loc(pointer), std::move(message));
}

void Context::warn(std::string message) const {
  if (warnings) warnings->push_back(path + ": warning: " + std::move(message));
}

std::optional<json::Node> Context::node(const std::string& pointer) const {
  if (!doc) return std::nullopt;
  std::optional<json::Node> n = doc->root();
  size_t at = 0;
  while (n && at < pointer.size()) {
    const size_t next = pointer.find('/', at + 1);
    const std::string part =
        pointer.substr(at + 1, next == std::string::npos ? next : next - at - 1);
    at = next == std::string::npos ? pointer.size() : next;
    if (n->isArray()) {
      char* end = nullptr;
      const unsigned long i = std::strtoul(part.c_str(), &end, 10);
      if (part.empty() || *end != '\0' || i >= n->size()) return std::nullopt;
      n = n->at(i);
    } else {
      n = n->find(part);
    }
  }
  return n;
}

std::string ptr(const char* array, size_t index) {
  return "/" + std::string(array) + "/" + std::to_string(index);
}

}  // namespace fx::scene::detail
