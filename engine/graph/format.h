// Texture formats the graph knows about. Pure data: the GL mapping lives in engine/gl.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace fx::graph {

enum class Format : uint8_t {
  rgba8,
  srgb8_alpha8,
  rgba16f,
  rgba32f,
  r8,
  rg8,
  r16f,
  rg16f,
  r32f,
  rg32f,
  r11g11b10f,
  rgb10a2,
  depth32f,
  depth24_stencil8,
  stencil8,
};

[[nodiscard]] std::string_view formatName(Format f);
[[nodiscard]] std::optional<Format> parseFormat(std::string_view name);
[[nodiscard]] uint32_t bytesPerPixel(Format f);
[[nodiscard]] bool isDepthOrStencil(Format f);

// Every format name, in enum order; for error suggestions and docs.
[[nodiscard]] const std::string_view* allFormatNames(int* count);

}  // namespace fx::graph
