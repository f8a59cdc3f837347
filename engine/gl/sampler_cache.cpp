#include "engine/gl/sampler_cache.h"

#include <glad/gl.h>

namespace fx::gl {
namespace {

GLint glFilter(effect::Filter f, bool min) {
  switch (f) {
    case effect::Filter::nearest: return GL_NEAREST;
    case effect::Filter::linear: return GL_LINEAR;
    case effect::Filter::mipmap: return min ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR;
  }
  return GL_LINEAR;
}

GLint glWrap(effect::Wrap w) {
  switch (w) {
    case effect::Wrap::clamp: return GL_CLAMP_TO_EDGE;
    case effect::Wrap::repeat: return GL_REPEAT;
    case effect::Wrap::mirror: return GL_MIRRORED_REPEAT;
  }
  return GL_CLAMP_TO_EDGE;
}

}  // namespace

SamplerCache::~SamplerCache() {
  for (auto& [key, s] : samplers_) glDeleteSamplers(1, &s);
}

uint32_t SamplerCache::get(effect::Filter filter, effect::Wrap wrap) {
  const int key = int(filter) * 8 + int(wrap);
  if (auto it = samplers_.find(key); it != samplers_.end()) return it->second;
  GLuint s = 0;
  glCreateSamplers(1, &s);
  glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, glFilter(filter, true));
  glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, glFilter(filter, false));
  for (GLenum axis : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glSamplerParameteri(s, axis, glWrap(wrap));
  samplers_[key] = s;
  return s;
}

}  // namespace fx::gl
