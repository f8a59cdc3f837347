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

}  // namespace

void TexturePool::deleteSlot(const Slot& s) {
  // Views first: each holds a reference to the storage.
  for (const auto& [format, view] : s.views) glDeleteTextures(1, &view);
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
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, key.mips ? mipLevels(key.width, key.height) : 1,
                     glFormat(key.format).internalFormat, key.width, key.height);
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
  auto list = slots_.find(key);
  if (list == slots_.end()) return 0;
  for (Slot& s : list->second) {
    if (s.texture != storage) continue;
    for (const auto& [f, view] : s.views)
      if (f == format) return view;
    // glTextureView needs a name that has never been bound, hence glGenTextures rather than
    // glCreateTextures. The view shares the storage's memory: it allocates nothing.
    GLuint view = 0;
    glGenTextures(1, &view);
    glTextureView(view, GL_TEXTURE_2D, storage, glFormat(format).internalFormat, 0,
                  key.mips ? mipLevels(key.width, key.height) : 1, 0, 1);
    setSampling(view);
    s.views.emplace_back(format, view);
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
        glDeleteTextures(1, &s.views[v].second);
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
