// Sampler objects, one per (filter, wrap) pair, made on first use and kept for the executor's
// life: a chain has a handful of combinations at most.
#pragma once

#include <cstdint>
#include <map>

#include "engine/effect/effect.h"

namespace fx::gl {

class SamplerCache {
 public:
  SamplerCache() = default;
  SamplerCache(const SamplerCache&) = delete;
  SamplerCache& operator=(const SamplerCache&) = delete;
  ~SamplerCache();

  [[nodiscard]] uint32_t get(effect::Filter filter, effect::Wrap wrap);
  [[nodiscard]] size_t size() const { return samplers_.size(); }

 private:
  std::map<int, uint32_t> samplers_;  // filter * 8 + wrap -> sampler object
};

}  // namespace fx::gl
