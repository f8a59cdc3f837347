#include "engine/gl/texture_assets.h"

#include <glad/gl.h>

#include <algorithm>

#include "engine/core/image.h"
#include "engine/effect/cube_lut.h"
#include "engine/gl/texture_pool.h"
#include "engine/gl/texture_upload.h"

namespace fx::gl {
namespace {

Result<uint32_t> createLut(const std::string& path, TextureAssets::LutDomain* domain) {
  auto lut = effect::loadCube(path);
  if (!lut) return lut.errors();
  std::copy_n(lut->domainMin, 3, domain->min);
  std::copy_n(lut->domainMax, 3, domain->max);
  const int n = lut->size;
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_3D, 1, &tex);
  // 32-bit floats: a grade LUT's steps are small, and fp16 would add error to every lookup.
  glTextureStorage3D(tex, 1, GL_RGB32F, n, n, n);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage3D(tex, 0, 0, 0, 0, n, n, n, GL_RGB, GL_FLOAT, lut->rgb.data());
  return uint32_t(tex);
}

}  // namespace

TextureAssets::~TextureAssets() {
  for (auto& [key, tex] : textures_) glDeleteTextures(1, &tex);
}

Result<uint32_t> TextureAssets::get(const effect::TextureAsset& asset) {
  const bool mips = asset.filter == effect::Filter::mipmap;
  const std::string key = asset.path + (asset.srgb ? "|srgb" : "|raw") + (mips ? "|mips" : "");
  if (auto it = textures_.find(key); it != textures_.end()) {
    used_[it->second] = true;
    return it->second;
  }
  uint32_t tex = 0;
  if (asset.lut3d) {
    LutDomain domain;
    auto lut = createLut(asset.path, &domain);
    if (!lut) return atNamingSite(lut.errors(), asset.path, asset.namedAt);
    tex = lut.value();
    domains_[tex] = domain;
  } else {
    auto image = loadImage(asset.path, asset.srgb ? ColorSpace::srgb_to_linear : ColorSpace::raw);
    if (!image) return atNamingSite(image.errors(), asset.path, asset.namedAt);
    const int levels = mips ? mipLevels(image->width, image->height) : 1;
    tex = createTexture(image.value(), graph::Format::rgba16f, levels);
  }
  textures_[key] = tex;
  used_[tex] = true;
  return tex;
}

const TextureAssets::LutDomain* TextureAssets::lutDomain(uint32_t texture) const {
  auto it = domains_.find(texture);
  return it == domains_.end() ? nullptr : &it->second;
}

void TextureAssets::invalidate(const std::string& path) {
  for (auto it = textures_.begin(); it != textures_.end();) {
    if (it->first.compare(0, path.size() + 1, path + "|") == 0) {
      domains_.erase(it->second);
      used_.erase(it->second);
      glDeleteTextures(1, &it->second);
      it = textures_.erase(it);
    } else {
      ++it;
    }
  }
}

void TextureAssets::trimUnused() {
  for (auto it = textures_.begin(); it != textures_.end();) {
    if (!used_[it->second]) {
      domains_.erase(it->second);
      used_.erase(it->second);
      glDeleteTextures(1, &it->second);
      it = textures_.erase(it);
    } else {
      used_[it->second] = false;
      ++it;
    }
  }
}

}  // namespace fx::gl
