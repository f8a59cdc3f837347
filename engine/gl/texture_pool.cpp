#include "engine/gl/texture_pool.h"

#include <glad/gl.h>

#include <algorithm>

#include "engine/gl/gl_format.h"

namespace fx::gl {
namespace {

// Sampler objects set the filtering passes need; these are the defaults a bare bind sees.
void setSampling(GLuint tex) {
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

int levelCount(const TextureKey& key) {
  return key.mips ? mipLevels(key.width, key.height) : key.levels;
}

GLenum targetOf(const TextureKey& key) {
  return key.layers > 1 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
}

}  // namespace

void TexturePool::deleteSlot(const Slot& s) {
  // Views first: each holds a reference to the storage.
  for (const View& v : s.views) glDeleteTextures(1, &v.texture);
  glDeleteTextures(1, &s.texture);
}

TexturePool::~TexturePool() {
  for (auto& [key, list] : slots_)
    for (const Slot& s : list) deleteSlot(s);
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
  // Earlier errors are the debug output's to report; only this allocation's is asked for. The
  // drain is bounded: a lost context may report an error on every call.
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  GLuint tex = 0;
  glCreateTextures(targetOf(key), 1, &tex);
  if (key.layers > 1)
    glTextureStorage3D(tex, levelCount(key), glFormat(key.format).internalFormat, key.width,
                       key.height, key.layers);
  else
    glTextureStorage2D(tex, levelCount(key), glFormat(key.format).internalFormat, key.width,
                       key.height);
  if (glGetError() != GL_NO_ERROR) {
    glDeleteTextures(1, &tex);
    if (!failure_) failure_ = key;
    return 0;
  }
  setSampling(tex);
  ++allocations_;
  Slot slot{tex, true, {}};
  slot.fresh = true;
  list.push_back(std::move(slot));
  return tex;
}

uint32_t TexturePool::view(const TextureKey& key, uint32_t storage, graph::Format format) {
  if (format == key.format) return storage;
  return viewOf(key, storage, format, -1, -1);
}

uint32_t TexturePool::levelView(const TextureKey& key, uint32_t storage, graph::Format format,
                                int mip, int layer) {
  return viewOf(key, storage, format, mip, layer);
}

uint32_t TexturePool::viewOf(const TextureKey& key, uint32_t storage, graph::Format format, int mip,
                             int layer) {
  auto list = slots_.find(key);
  if (list == slots_.end()) return 0;
  for (Slot& s : list->second) {
    if (s.texture != storage) continue;
    for (const View& v : s.views)
      if (v.format == format && v.mip == mip && v.layer == layer) return v.texture;
    // glTextureView needs a name that has never been bound, hence glGenTextures rather than
    // glCreateTextures. The view shares the storage's memory: it allocates nothing. The whole
    // storage keeps its target and every level and layer; one level of one layer is a 2D view.
    GLuint view = 0;
    glGenTextures(1, &view);
    const GLenum internal = glFormat(format).internalFormat;
    if (mip < 0)
      glTextureView(view, targetOf(key), storage, internal, 0, GLuint(levelCount(key)), 0,
                    GLuint(key.layers));
    else
      glTextureView(view, GL_TEXTURE_2D, storage, internal, GLuint(mip), 1, GLuint(layer), 1);
    setSampling(view);
    s.views.push_back({format, mip, layer, view});
    return view;
  }
  return 0;
}

void TexturePool::beginPlan() {
  failure_.reset();
  for (auto& [key, list] : slots_)
    for (Slot& s : list) {
      s.usedBefore = s.used;
      s.used = s.fresh = false;
      s.viewsBefore = s.views.size();
    }
}

void TexturePool::abortPlan() {
  for (auto it = slots_.begin(); it != slots_.end();) {
    std::vector<Slot>& list = it->second;
    for (Slot& s : list) {
      if (s.fresh) {
        deleteSlot(s);
        continue;
      }
      // Views made for the aborted plan go too; the running plan's stay.
      for (size_t v = s.viewsBefore; v < s.views.size(); ++v)
        glDeleteTextures(1, &s.views[v].texture);
      s.views.resize(s.viewsBefore);
      s.used = s.usedBefore;
    }
    list.erase(std::remove_if(list.begin(), list.end(), [](const Slot& s) { return s.fresh; }),
               list.end());
    it = list.empty() ? slots_.erase(it) : std::next(it);
  }
  failure_.reset();
}

void TexturePool::trim() {
  for (auto it = slots_.begin(); it != slots_.end();) {
    std::vector<Slot>& list = it->second;
    for (const Slot& s : list)
      if (!s.used) deleteSlot(s);
    list.erase(std::remove_if(list.begin(), list.end(), [](const Slot& s) { return !s.used; }),
               list.end());
    it = list.empty() ? slots_.erase(it) : std::next(it);
  }
}

size_t TexturePool::liveTextures() const {
  size_t n = 0;
  for (const auto& [key, list] : slots_)
    for (const Slot& s : list) n += 1 + s.views.size();
  return n;
}

}  // namespace fx::gl
