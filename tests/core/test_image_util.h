// Helpers for the image tests: a per-process scratch folder, raw file bytes, and a minimal PNG
// encoder (stored deflate blocks) for bit depths and channel counts stb_image_write can't make.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fx::test {

inline std::string scratchPath(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fxgraph-test-image-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

inline void writeText(const std::string& path, const std::string& text) {
  writeBytes(path, std::vector<unsigned char>(text.begin(), text.end()));
}

inline std::vector<unsigned char> readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

inline uint32_t crc32(const unsigned char* p, size_t n, uint32_t crc = 0) {
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

inline void putBE32(std::vector<unsigned char>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(uint8_t(v >> s));
}

inline void pngChunk(std::vector<unsigned char>& out, const char* type,
                     const std::vector<unsigned char>& data) {
  putBE32(out, uint32_t(data.size()));
  std::vector<unsigned char> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  putBE32(out, crc32(body.data(), body.size()));
}

// colorType: 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA. samples: width*height*channels values,
// top row first, each < 2^depth (depth 8 or 16).
inline std::vector<unsigned char> makePng(int width, int height, int depth, int colorType,
                                          const std::vector<uint16_t>& samples) {
  const int channels = colorType == 0 ? 1 : colorType == 2 ? 3 : colorType == 4 ? 2 : 4;
  const size_t rowSamples = size_t(width) * size_t(channels);
  std::vector<unsigned char> raw;
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (size_t i = 0; i < rowSamples; ++i) {
      const uint16_t s = samples[size_t(y) * rowSamples + i];
      if (depth == 16) raw.push_back(uint8_t(s >> 8));
      raw.push_back(uint8_t(s & 0xFF));
    }
  }
  std::vector<unsigned char> z = {0x78, 0x01};
  for (size_t pos = 0; pos < raw.size() || pos == 0;) {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    z.push_back(pos + n == raw.size() ? 1 : 0);
    z.push_back(uint8_t(n & 0xFF));
    z.push_back(uint8_t(n >> 8));
    z.push_back(uint8_t(~n & 0xFF));
    z.push_back(uint8_t((~n >> 8) & 0xFF));
    z.insert(z.end(), raw.begin() + long(pos), raw.begin() + long(pos + n));
    pos += n;
    if (n == 0) break;
  }
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  putBE32(z, (b << 16) | a);
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> ihdr;
  putBE32(ihdr, uint32_t(width));
  putBE32(ihdr, uint32_t(height));
  ihdr.insert(ihdr.end(), {uint8_t(depth), uint8_t(colorType), 0, 0, 0});
  pngChunk(png, "IHDR", ihdr);
  pngChunk(png, "IDAT", z);
  pngChunk(png, "IEND", {});
  return png;
}

}  // namespace fx::test
