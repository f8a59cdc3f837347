// GL textures keyed by descriptor, reused across frames and across plans: a recompiled plan
// with the same descriptors allocates nothing. Each texture is immutable storage, so it can also
// be seen in another format of its view class through a texture view (glTextureView): the
// executor's view-class aliasing (docs/compiler.md, "View classes"). Views belong to their
// storage, are made once and deleted with it. Also counts live objects, for leak tests.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "engine/graph/format.h"

namespace fx::gl {

struct TextureKey {
  graph::Format format;
  int width, height;
  bool mips = false;  // a full mip chain
  bool operator<(const TextureKey& o) const {
    return std::tie(format, width, height, mips) < std::tie(o.format, o.width, o.height, o.mips);
  }
};

// Levels of a full mip chain down to 1x1.
[[nodiscard]] int mipLevels(int width, int height);

class TexturePool {
 public:
  TexturePool() = default;
  TexturePool(const TexturePool&) = delete;
  TexturePool& operator=(const TexturePool&) = delete;
  ~TexturePool();

  // A texture of `key` not handed out since the last beginPlan(); created when none is free.
  [[nodiscard]] uint32_t acquire(const TextureKey& key);
  // A view of `storage` (a texture acquire(key) returned since the last beginPlan()) in `format`,
  // which must be in the view class of key.format; the storage itself when the formats are equal.
  [[nodiscard]] uint32_t view(const TextureKey& key, uint32_t storage, graph::Format format);
  // Everything handed out becomes free again (call before assigning a new plan's textures).
  void beginPlan();
  // Deletes the textures that the last plan did not take.
  void trim();

  // Storage textures plus their views.
  [[nodiscard]] size_t liveTextures() const;
  [[nodiscard]] uint64_t allocations() const { return allocations_; }

 private:
  struct Slot {
    uint32_t texture;
    bool used;
    std::vector<std::pair<graph::Format, uint32_t>> views;  // made by view(), by format
  };
  static void deleteSlot(const Slot& s);

  std::map<TextureKey, std::vector<Slot>> slots_;
  uint64_t allocations_ = 0;
};

}  // namespace fx::gl
