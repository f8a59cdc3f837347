// graph::Format -> GL enums.
#pragma once

#include <cstdint>

#include "engine/graph/format.h"

namespace fx::gl {

struct GlFormat {
  uint32_t internalFormat;  // for glTextureStorage2D
  uint32_t attachment;      // GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT, ...
};

[[nodiscard]] GlFormat glFormat(graph::Format f);

}  // namespace fx::gl
