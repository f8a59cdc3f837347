#include "engine/gl/texture_pool.h"

#include <glad/gl.h>

#include <algorithm>

#include "engine/gl/gl_format.h"

namespace fx::gl {

TexturePool::~TexturePool() {
  for (auto& [key, list] : slots_)
    for (Slot& s : list) glDeleteTextures(1, &s.texture);
}

int mipLevels(int width, int height) {
  int levels = 1;
  for (int s = std::max(width, height); s > 1; s /= 2) ++levels;
  return levels;
}

uint32_t TexturePool::acquire(const TextureKey& key) {
  std::vector<Slot>& list = slots_[key];
  for (Slot& s : list)
    if (!s.used) {
      s.used = true;
      return s.texture;
    }
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, key.mips ? mipLevels(key.width, key.height) : 1,
                     glFormat(key.format).internalFormat, key.width, key.height);
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  ++allocations_;
  list.push_back({tex, true});
  return tex;
}

void TexturePool::beginPlan() {
  for (auto& [key, list] : slots_)
    for (Slot& s : list) s.used = false;
}

void TexturePool::trim() {
  for (auto it = slots_.begin(); it != slots_.end();) {
    std::vector<Slot>& list = it->second;
    for (const Slot& s : list)
      if (!s.used) glDeleteTextures(1, &s.texture);
    list.erase(std::remove_if(list.begin(), list.end(), [](const Slot& s) { return !s.used; }),
               list.end());
    it = list.empty() ? slots_.erase(it) : std::next(it);
  }
}

size_t TexturePool::liveTextures() const {
  size_t n = 0;
  for (const auto& [key, list] : slots_) n += list.size();
  return n;
}

}  // namespace fx::gl
