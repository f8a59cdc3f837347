// Validates a Radiance HDR stream before stb_image decodes it. stb 2.27 reads zeros past the end
// of a memory buffer: a truncated flat file decodes silently as black, and a truncated RLE
// scanline loops forever (a zero run count never advances). This walk mirrors stb's parser
// exactly and proves every byte it will read exists.
#include <string>

#include "engine/core/image_file.h"

namespace fx::detail {

namespace {

// One header line, without its '\n'; false at the end of the data.
bool readLine(const std::vector<unsigned char>& b, size_t& pos, std::string& line) {
  if (pos >= b.size()) return false;
  line.clear();
  while (pos < b.size() && b[pos] != '\n') line += char(b[pos++]);
  if (pos < b.size()) ++pos;
  return true;
}

// "-Y H +X W" with positive decimal integers, as stb accepts it (other orientations are not).
bool parseResolution(const std::string& line, long& w, long& h) {
  size_t i = 0;
  auto number = [&](long& out) {
    const size_t start = i;
    out = 0;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9' && i - start < 9)
      out = out * 10 + (line[i++] - '0');
    return i > start;
  };
  if (line.compare(0, 3, "-Y ") != 0) return false;
  i = 3;
  if (!number(h)) return false;
  while (i < line.size() && line[i] == ' ') ++i;
  if (line.compare(i, 3, "+X ") != 0) return false;
  i += 3;
  return number(w) && i == line.size();
}

}  // namespace

Status checkHdrStream(const std::string& path, const std::vector<unsigned char>& b) {
  size_t pos = 0;
  std::string line;
  if (!readLine(b, pos, line) || (line != "#?RADIANCE" && line != "#?RGBE"))
    return fileError(path, "not a Radiance HDR file (expected a #?RADIANCE header)");
  bool rgbe = false;
  for (;;) {
    if (!readLine(b, pos, line)) return fileError(path, "truncated HDR header");
    if (line.empty()) break;
    if (line == "FORMAT=32-bit_rle_rgbe") rgbe = true;
  }
  if (!rgbe) return fileError(path, "unsupported HDR format (expected FORMAT=32-bit_rle_rgbe)");
  long w = 0, h = 0;
  if (!readLine(b, pos, line) || !parseResolution(line, w, h))
    return fileError(
        path, "unsupported HDR resolution line '" + line + "' (expected '-Y height +X width')");
  if (Status s = checkClaimedSize(path, "HDR", w, h); !s) return s;
  const size_t flatBytes = size_t(w) * size_t(h) * 4;
  const Error truncated = fileError(path, "truncated HDR data");
  if (w < 8 || w >= 32768) return b.size() - pos >= flatBytes ? Status(Ok{}) : Status(truncated);
  for (long y = 0; y < h; ++y) {
    if (b.size() - pos < 4) return truncated;
    if (b[pos] != 2 || b[pos + 1] != 2 || (b[pos + 2] & 0x80)) {
      // Not RLE: stb decodes the whole image flat from here.
      return b.size() - pos >= flatBytes ? Status(Ok{}) : Status(truncated);
    }
    if (((long(b[pos + 2]) << 8) | long(b[pos + 3])) != w)
      return fileError(path, "corrupt HDR data: a scanline's length is not the image width");
    pos += 4;
    for (int channel = 0; channel < 4; ++channel) {
      for (long x = 0; x < w;) {
        if (pos >= b.size()) return truncated;
        int count = b[pos++];
        const bool run = count > 128;
        if (run) count -= 128;
        if (count == 0 || count > w - x) return fileError(path, "corrupt HDR data: bad run length");
        const size_t need = run ? 1 : size_t(count);
        if (b.size() - pos < need) return truncated;
        pos += need;
        x += count;
      }
    }
  }
  return Ok{};
}

}  // namespace fx::detail
