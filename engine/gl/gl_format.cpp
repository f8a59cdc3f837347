#include "engine/gl/gl_format.h"

#include <glad/gl.h>

namespace fx::gl {

GlFormat glFormat(graph::Format f) {
  using graph::Format;
  switch (f) {
    case Format::rgba8: return {GL_RGBA8, GL_RGBA, GL_COLOR_ATTACHMENT0, 4};
    case Format::srgb8_alpha8: return {GL_SRGB8_ALPHA8, GL_RGBA, GL_COLOR_ATTACHMENT0, 4};
    case Format::rgba16f: return {GL_RGBA16F, GL_RGBA, GL_COLOR_ATTACHMENT0, 4};
    case Format::rgba32f: return {GL_RGBA32F, GL_RGBA, GL_COLOR_ATTACHMENT0, 4};
    case Format::r8: return {GL_R8, GL_RED, GL_COLOR_ATTACHMENT0, 1};
    case Format::rg8: return {GL_RG8, GL_RG, GL_COLOR_ATTACHMENT0, 2};
    case Format::r16f: return {GL_R16F, GL_RED, GL_COLOR_ATTACHMENT0, 1};
    case Format::rg16f: return {GL_RG16F, GL_RG, GL_COLOR_ATTACHMENT0, 2};
    case Format::r32f: return {GL_R32F, GL_RED, GL_COLOR_ATTACHMENT0, 1};
    case Format::rg32f: return {GL_RG32F, GL_RG, GL_COLOR_ATTACHMENT0, 2};
    case Format::r11g11b10f: return {GL_R11F_G11F_B10F, GL_RGB, GL_COLOR_ATTACHMENT0, 3};
    case Format::rgb10a2: return {GL_RGB10_A2, GL_RGBA, GL_COLOR_ATTACHMENT0, 4};
    case Format::depth32f:
      return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_DEPTH_ATTACHMENT, 1};
    case Format::depth24_stencil8:
      return {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_DEPTH_STENCIL_ATTACHMENT, 2};
    case Format::stencil8: return {GL_STENCIL_INDEX8, GL_STENCIL_INDEX, GL_STENCIL_ATTACHMENT, 1};
  }
  return {GL_RGBA16F, GL_RGBA, GL_COLOR_ATTACHMENT0, 4};
}

}  // namespace fx::gl
