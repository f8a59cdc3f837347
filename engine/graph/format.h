// Texture formats the graph knows about. Pure data: the GL mapping lives in engine/gl.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace fx::graph {

// Every format once: its name, bytes per pixel and whether it is depth or stencil.
// clang-format off
#define FX_FORMATS(X) \
  X(rgba8, 4, false) \
  X(srgb8_alpha8, 4, false) \
  X(rgba16f, 8, false) \
  X(rgba32f, 16, false) \
  X(r8, 1, false) \
  X(rg8, 2, false) \
  X(r16f, 2, false) \
  X(rg16f, 4, false) \
  X(r32f, 4, false) \
  X(rg32f, 8, false) \
  X(r11g11b10f, 4, false) \
  X(rgb10a2, 4, false) \
  X(depth32f, 4, true) \
  X(depth24_stencil8, 4, true) \
  X(stencil8, 1, true)
// clang-format on

#define FX_FORMAT_ENUM(name, bytes, depthStencil) name,
enum class Format : uint8_t { FX_FORMATS(FX_FORMAT_ENUM) };
#undef FX_FORMAT_ENUM

[[nodiscard]] std::string_view formatName(Format f);
[[nodiscard]] std::optional<Format> parseFormat(std::string_view name);
[[nodiscard]] uint32_t bytesPerPixel(Format f);
[[nodiscard]] bool isDepthOrStencil(Format f);

// The GL view-compatibility class of a format (GL 4.5, table 8.22, "Compatible internal formats
// for TextureView"): its bits per texel for a colour format (128, 96, 64, 48, 32, 24, 16 or 8),
// 0 for a depth or stencil format, which a view can only show as itself. Storage allocated in
// one format can be viewed in any other format of its class (docs/compiler.md, "View classes").
[[nodiscard]] uint32_t viewClassBits(Format f);
// Formats a and b may share one storage through texture views.
[[nodiscard]] bool sameViewClass(Format a, Format b);

// Every format name, in enum order; for error suggestions and docs.
[[nodiscard]] const std::vector<std::string_view>& allFormatNames();

}  // namespace fx::graph
