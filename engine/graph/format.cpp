#include "engine/graph/format.h"

namespace fx::graph {
namespace {

struct FormatInfo {
  std::string_view name;
  uint32_t bytes;
  bool depthStencil;
};

// Indexed by Format; keep in enum order.
constexpr FormatInfo kFormats[] = {
    {"rgba8", 4, false},      {"srgb8_alpha8", 4, false},
    {"rgba16f", 8, false},    {"rgba32f", 16, false},
    {"r8", 1, false},         {"rg8", 2, false},
    {"r16f", 2, false},       {"rg16f", 4, false},
    {"r32f", 4, false},       {"rg32f", 8, false},
    {"r11g11b10f", 4, false}, {"rgb10a2", 4, false},
    {"depth32f", 4, true},    {"depth24_stencil8", 4, true},
    {"stencil8", 1, true},
};
constexpr int kFormatCount = int(sizeof(kFormats) / sizeof(kFormats[0]));

constexpr std::string_view kNames[] = {
    kFormats[0].name,  kFormats[1].name,  kFormats[2].name,  kFormats[3].name,  kFormats[4].name,
    kFormats[5].name,  kFormats[6].name,  kFormats[7].name,  kFormats[8].name,  kFormats[9].name,
    kFormats[10].name, kFormats[11].name, kFormats[12].name, kFormats[13].name, kFormats[14].name,
};
static_assert(sizeof(kNames) / sizeof(kNames[0]) == kFormatCount);
static_assert(int(Format::stencil8) + 1 == kFormatCount);

}  // namespace

std::string_view formatName(Format f) { return kFormats[int(f)].name; }

std::optional<Format> parseFormat(std::string_view name) {
  for (int i = 0; i < kFormatCount; ++i)
    if (kFormats[i].name == name) return Format(i);
  return std::nullopt;
}

uint32_t bytesPerPixel(Format f) { return kFormats[int(f)].bytes; }
bool isDepthOrStencil(Format f) { return kFormats[int(f)].depthStencil; }

const std::string_view* allFormatNames(int* count) {
  *count = kFormatCount;
  return kNames;
}

}  // namespace fx::graph
