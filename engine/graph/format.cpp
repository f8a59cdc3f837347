#include "engine/graph/format.h"

namespace fx::graph {
namespace {

struct FormatInfo {
  std::string_view name;
  uint32_t bytes;
  bool depthStencil;
};

// Indexed by Format.
#define FX_FORMAT_INFO(name, bytes, depthStencil) {#name, bytes, depthStencil},
constexpr FormatInfo kFormats[] = {FX_FORMATS(FX_FORMAT_INFO)};
#undef FX_FORMAT_INFO
constexpr int kFormatCount = int(sizeof(kFormats) / sizeof(kFormats[0]));

}  // namespace

std::string_view formatName(Format f) { return kFormats[int(f)].name; }

std::optional<Format> parseFormat(std::string_view name) {
  for (int i = 0; i < kFormatCount; ++i)
    if (kFormats[i].name == name) return Format(i);
  return std::nullopt;
}

uint32_t bytesPerPixel(Format f) { return kFormats[int(f)].bytes; }
bool isDepthOrStencil(Format f) { return kFormats[int(f)].depthStencil; }

// Every colour format the graph knows is uncompressed, and GL's classes of uncompressed colour
// formats are their texel sizes; depth and stencil formats are in no class.
uint32_t viewClassBits(Format f) { return isDepthOrStencil(f) ? 0 : 8 * bytesPerPixel(f); }

bool sameViewClass(Format a, Format b) {
  return a == b || (viewClassBits(a) != 0 && viewClassBits(a) == viewClassBits(b));
}

const std::vector<std::string_view>& allFormatNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const FormatInfo& f : kFormats) out.push_back(f.name);
    return out;
  }();
  return names;
}

}  // namespace fx::graph
