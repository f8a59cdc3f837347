#include "engine/gl/gl_format.h"

#include <glad/gl.h>

namespace fx::gl {

GlFormat glFormat(graph::Format f) {
  using graph::Format;
  switch (f) {
    case Format::rgba8: return {GL_RGBA8, GL_COLOR_ATTACHMENT0};
    case Format::srgb8_alpha8: return {GL_SRGB8_ALPHA8, GL_COLOR_ATTACHMENT0};
    case Format::rgba16f: return {GL_RGBA16F, GL_COLOR_ATTACHMENT0};
    case Format::rgba32f: return {GL_RGBA32F, GL_COLOR_ATTACHMENT0};
    case Format::r8: return {GL_R8, GL_COLOR_ATTACHMENT0};
    case Format::rg8: return {GL_RG8, GL_COLOR_ATTACHMENT0};
    case Format::r16f: return {GL_R16F, GL_COLOR_ATTACHMENT0};
    case Format::rg16f: return {GL_RG16F, GL_COLOR_ATTACHMENT0};
    case Format::r32f: return {GL_R32F, GL_COLOR_ATTACHMENT0};
    case Format::rg32f: return {GL_RG32F, GL_COLOR_ATTACHMENT0};
    case Format::r11g11b10f: return {GL_R11F_G11F_B10F, GL_COLOR_ATTACHMENT0};
    case Format::rgb10a2: return {GL_RGB10_A2, GL_COLOR_ATTACHMENT0};
    case Format::depth32f: return {GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT};
    case Format::depth24_stencil8: return {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT};
    case Format::stencil8: return {GL_STENCIL_INDEX8, GL_STENCIL_ATTACHMENT};
  }
  return {GL_RGBA16F, GL_COLOR_ATTACHMENT0};
}

}  // namespace fx::gl
