#include "engine/gl/texture_upload.h"

#include <glad/gl.h>

#include <cstring>

#include "engine/gl/gl_format.h"

namespace fx::gl {
namespace {

std::vector<float> flipRows(const std::vector<float>& rgba, int width, int height) {
  std::vector<float> out(rgba.size());
  const size_t row = size_t(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(&out[size_t(height - 1 - y) * row], &rgba[size_t(y) * row], row * sizeof(float));
  return out;
}

}  // namespace

uint32_t createTexture(const Image& image, graph::Format format, int levels) {
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, levels, glFormat(format).internalFormat, image.width, image.height);
  uploadImage(tex, image);
  if (levels > 1) glGenerateTextureMipmap(tex);
  return tex;
}

void uploadImage(uint32_t texture, const Image& image) {
  const std::vector<float> rows = flipRows(image.rgba, image.width, image.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(texture, 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, rows.data());
}

Image readTexture(uint32_t texture, graph::Format format, int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  std::vector<float> rgba(size_t(width) * size_t(height) * 4, 0.0f);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  if (graph::isDepthOrStencil(format)) {
    std::vector<float> depth(size_t(width) * size_t(height));
    glGetTextureImage(texture, 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(depth.size() * 4),
                      depth.data());
    for (size_t k = 0; k < depth.size(); ++k) {
      rgba[k * 4] = depth[k];
      rgba[k * 4 + 3] = 1.0f;
    }
  } else {
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * 4), rgba.data());
  }
  img.rgba = flipRows(rgba, width, height);
  return img;
}

std::vector<uint8_t> readTextureRgba8(uint32_t texture, int width, int height) {
  std::vector<uint8_t> px(size_t(width) * size_t(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(texture, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
  return px;
}

}  // namespace fx::gl
