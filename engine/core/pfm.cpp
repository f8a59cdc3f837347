// Portable Float Map: "PF" (RGB) or "Pf" (grey), then width, height and a scale whose sign
// gives the byte order (negative: little-endian), each separated by whitespace; one whitespace
// byte, then fp32 samples with the rows BOTTOM to top. The scale's magnitude is ignored.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "engine/core/image.h"
#include "engine/core/image_file.h"

namespace fx {

namespace {

using detail::fileError;

bool isSpace(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Reads one whitespace-delimited header token; false at the end of the header bytes.
bool nextToken(const std::vector<unsigned char>& b, size_t& pos, std::string& tok) {
  while (pos < b.size() && isSpace(b[pos])) ++pos;
  tok.clear();
  while (pos < b.size() && !isSpace(b[pos]) && tok.size() < 64) tok += char(b[pos++]);
  return !tok.empty();
}

bool parseInt(const std::string& s, long& out) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  return std::from_chars(s.data(), s.data() + s.size(), out).ec == std::errc();
}

float readFloat(const unsigned char* p, bool littleEndian) {
  const uint32_t u =
      littleEndian
          ? uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24
          : uint32_t(p[3]) | uint32_t(p[2]) << 8 | uint32_t(p[1]) << 16 | uint32_t(p[0]) << 24;
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

void writeFloatLE(unsigned char* p, float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  for (int i = 0; i < 4; ++i) p[i] = (u >> (8 * i)) & 0xFF;
}

}  // namespace

Result<Image> parsePfm(const std::vector<unsigned char>& bytes, const std::string& path) {
  size_t pos = 0;
  std::string magic, ws, hs, scaleText;
  if (!nextToken(bytes, pos, magic) || (magic != "PF" && magic != "Pf"))
    return fileError(path, "not a PFM file (expected 'PF' or 'Pf' at the start)");
  const int channels = magic == "PF" ? 3 : 1;
  long w = 0, h = 0;
  if (!nextToken(bytes, pos, ws) || !nextToken(bytes, pos, hs) || !parseInt(ws, w) ||
      !parseInt(hs, h))
    return fileError(path, "corrupt PFM header: expected the width and height as integers");
  if (Status s = detail::checkClaimedSize(path, "PFM", w, h); !s) return s.errors();
  if (!nextToken(bytes, pos, scaleText))
    return fileError(path, "corrupt PFM header: missing the scale");
  double scale = 0.0;  // from_chars: independent of the C locale, unlike strtod
  const char* last = scaleText.data() + scaleText.size();
  const auto [end, ec] = std::from_chars(scaleText.data(), last, scale);
  if (ec != std::errc() || end != last || !std::isfinite(scale) || scale == 0.0)
    return fileError(
        path, "corrupt PFM header: the scale must be a non-zero number, got '" + scaleText + "'");
  // Exactly one whitespace byte separates the header from the samples.
  if (pos >= bytes.size() || !isSpace(bytes[pos]))
    return fileError(path, "corrupt PFM header: no whitespace after the scale");
  ++pos;
  const size_t count = size_t(w) * size_t(h) * size_t(channels);
  if (bytes.size() - pos < count * 4)
    return fileError(path, "truncated PFM data: expected " + std::to_string(count * 4) +
                               " bytes of samples, found " + std::to_string(bytes.size() - pos));
  const bool little = scale < 0;
  Image img;
  img.width = int(w);
  img.height = int(h);
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  const unsigned char* src = bytes.data() + pos;
  for (int fy = 0; fy < img.height; ++fy) {
    const int y = img.height - 1 - fy;  // file row 0 is the bottom row
    for (int x = 0; x < img.width; ++x, src += 4 * channels) {
      float* p = img.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = readFloat(src + 4 * (channels == 3 ? c : 0), little);
      p[3] = 1.0f;
    }
  }
  return img;
}

Status savePfm(const std::string& path, const Image& image) {
  if (Status s = detail::checkImage(path, image); !s) return s;
  const std::string header =
      "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
  std::vector<unsigned char> bytes(header.begin(), header.end());
  bytes.resize(header.size() + size_t(image.width) * size_t(image.height) * 12);
  unsigned char* dst = bytes.data() + header.size();
  for (int fy = 0; fy < image.height; ++fy) {
    const int y = image.height - 1 - fy;
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c, dst += 4) writeFloatLE(dst, image.pixel(x, y)[c]);
  }
  return detail::writeBinaryFile(path, bytes);
}

}  // namespace fx
