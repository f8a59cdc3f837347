#include "engine/gl/gpu_timers.h"

#include <glad/gl.h>

namespace fx::gl {

GpuTimers::~GpuTimers() {
  if (!queries_.empty()) glDeleteQueries(GLsizei(queries_.size()), queries_.data());
}

void GpuTimers::reset(int passes) {
  if (!queries_.empty()) glDeleteQueries(GLsizei(queries_.size()), queries_.data());
  passes_ = passes;
  queries_.assign(size_t(kFramesInFlight) * size_t(passes), 0);
  if (!queries_.empty())
    glCreateQueries(GL_TIME_ELAPSED, GLsizei(queries_.size()), queries_.data());
  issued_.assign(queries_.size(), false);
  latest_.assign(size_t(passes), -1.0);
  samples_.assign(size_t(passes), {});
  slot_ = -1;
}

void GpuTimers::collect(int slot, bool wait) {
  for (int p = 0; p < passes_; ++p) {
    const size_t q = size_t(slot) * size_t(passes_) + size_t(p);
    if (!issued_[q]) continue;
    GLint available = 0;
    glGetQueryObjectiv(queries_[q], GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available && !wait) continue;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries_[q], GL_QUERY_RESULT, &ns);
    issued_[q] = false;
    latest_[size_t(p)] = double(ns) * 1e-6;
    samples_[size_t(p)].push_back(latest_[size_t(p)]);
  }
}

void GpuTimers::beginFrame() {
  if (passes_ == 0) return;
  slot_ = (slot_ + 1) % kFramesInFlight;
  // This slot was last used kFramesInFlight frames ago; its results are normally ready. If the
  // GPU is that far behind, waiting is the only way to reuse the query objects.
  collect(slot_, true);
  for (int s = 1; s < kFramesInFlight; ++s) collect((slot_ + s) % kFramesInFlight, false);
}

void GpuTimers::begin(int pass) {
  if (slot_ < 0) return;
  const size_t q = size_t(slot_) * size_t(passes_) + size_t(pass);
  glBeginQuery(GL_TIME_ELAPSED, queries_[q]);
  issued_[q] = true;
}

void GpuTimers::end() {
  if (slot_ >= 0) glEndQuery(GL_TIME_ELAPSED);
}

void GpuTimers::collectAll() {
  for (int s = 0; s < kFramesInFlight; ++s) collect((slot_ + 1 + s) % kFramesInFlight, true);
}

}  // namespace fx::gl
