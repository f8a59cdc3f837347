// GpuScene's textures and samplers. Colour images (base colour, emissive) become SRGB8_ALPHA8 so
// sampling decodes sRGB in hardware; data images (normal, metallic-roughness, occlusion) stay
// linear: RGBA8, or RGBA16 for 16-bit files. An image used both ways gets both. Rows are
// uploaded top row first, so glTF's UV origin (the image's top-left) is GL's t = 0: no flip.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>

#include "engine/gl/scene/gpu_scene.h"
#include "engine/gl/texture_pool.h"

namespace fx::gl {
namespace {

template <class T>
std::vector<T> quantise(const Image& image, float scale) {
  std::vector<T> out(image.rgba.size());
  for (size_t k = 0; k < out.size(); ++k)
    out[k] = T(std::lround(std::clamp(image.rgba[k], 0.0f, 1.0f) * scale));
  return out;
}

// An immutable, mipmapped texture of the image; returns its name.
uint32_t uploadImage(const scene::TextureImage& img, bool color) {
  const Image& px = img.pixels;
  if (px.width <= 0 || px.height <= 0 || px.rgba.size() < size_t(px.width) * px.height * 4)
    return 0;
  const bool wide = img.bits > 8 && !color;
  const GLenum internal = color ? GL_SRGB8_ALPHA8 : wide ? GL_RGBA16 : GL_RGBA8;
  const int levels = mipLevels(px.width, px.height);
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, levels, internal, px.width, px.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (wide) {
    const std::vector<uint16_t> data = quantise<uint16_t>(px, 65535.0f);
    glTextureSubImage2D(tex, 0, 0, 0, px.width, px.height, GL_RGBA, GL_UNSIGNED_SHORT, data.data());
  } else {
    const std::vector<uint8_t> data = quantise<uint8_t>(px, 255.0f);
    glTextureSubImage2D(tex, 0, 0, 0, px.width, px.height, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glGenerateTextureMipmap(tex);
  return tex;
}

uint32_t makeSampler(const scene::Sampler& s) {
  GLuint id = 0;
  glCreateSamplers(1, &id);
  glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, GLint(s.minFilter));
  // Magnification has no mipmap modes; the loader keeps glTF's values, which are GL's.
  const bool magNearest = s.magFilter == scene::Filter::nearest;
  glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, magNearest ? GL_NEAREST : GL_LINEAR);
  glSamplerParameteri(id, GL_TEXTURE_WRAP_S, GLint(s.wrapS));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_T, GLint(s.wrapT));
  return id;
}

}  // namespace

void GpuScene::uploadTextures() {
  const scene::Scene& s = *scene_;
  std::vector<uint32_t> colorTex(s.images.size(), 0), dataTex(s.images.size(), 0);
  for (size_t i = 0; i < s.images.size(); ++i) {
    if (s.images[i].usedAsColor) colorTex[i] = uploadImage(s.images[i], true);
    if (s.images[i].usedAsData) dataTex[i] = uploadImage(s.images[i], false);
    for (uint32_t t : {colorTex[i], dataTex[i]})
      if (t) textures_.push_back(t);
  }
  std::vector<uint32_t> samplerOf(s.textures.size(), 0);
  for (size_t t = 0; t < s.textures.size(); ++t) {
    samplerOf[t] = makeSampler(s.textures[t].sampler);
    samplers_.push_back(samplerOf[t]);
  }

  bindings_.assign(s.materials.size() + 1, {});
  auto bind = [&](GpuMaterialBinding& b, int slot, const scene::TextureRef& ref, bool color) {
    if (ref.texture < 0 || size_t(ref.texture) >= s.textures.size()) return;
    const int image = s.textures[size_t(ref.texture)].image;
    if (image < 0 || size_t(image) >= s.images.size()) return;
    b.textures[slot] = color ? colorTex[size_t(image)] : dataTex[size_t(image)];
    b.samplers[slot] = b.textures[slot] ? samplerOf[size_t(ref.texture)] : 0;
  };
  for (size_t m = 0; m <= s.materials.size(); ++m) {
    const scene::Material& mat = m == 0 ? scene::kDefaultMaterial : s.materials[m - 1];
    GpuMaterialBinding& b = bindings_[m];
    bind(b, kSlotBaseColor, mat.baseColorTexture, true);
    bind(b, kSlotMetallicRoughness, mat.metallicRoughnessTexture, false);
    bind(b, kSlotNormal, mat.normalTexture, false);
    bind(b, kSlotOcclusion, mat.occlusionTexture, false);
    bind(b, kSlotEmissive, mat.emissiveTexture, true);
    b.blend = mat.alphaMode == scene::AlphaMode::blend;
    b.doubleSided = mat.doubleSided;
  }
}

}  // namespace fx::gl
