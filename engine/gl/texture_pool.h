// GL textures keyed by descriptor, reused across frames and across plans: a recompiled plan
// with the same descriptors allocates nothing. Each texture is immutable storage, so it can also
// be seen in another format of its view class through a texture view (glTextureView): the
// executor's view-class aliasing (docs/compiler.md, "View classes"). Views belong to their
// storage, are made once and deleted with it. Also counts live objects, for leak tests.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include "engine/graph/format.h"

namespace fx::gl {

struct TextureKey {
  graph::Format format;
  int width, height;
  bool mips = false;  // a full mip chain
  // Declared subresources (engine/graph/subresource.h): above 1 layer the storage is a 2D array.
  int levels = 1, layers = 1;
  bool operator<(const TextureKey& o) const {
    return std::tie(format, width, height, mips, levels, layers) <
           std::tie(o.format, o.width, o.height, o.mips, o.levels, o.layers);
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
  // 0 when the driver cannot create it (GL_OUT_OF_MEMORY): failure() then says which, and the
  // caller gives up the plan with abortPlan().
  [[nodiscard]] uint32_t acquire(const TextureKey& key);
  // A view of `storage` (a texture acquire(key) returned since the last beginPlan()) in `format`,
  // which must be in the view class of key.format; the storage itself when the formats are equal.
  [[nodiscard]] uint32_t view(const TextureKey& key, uint32_t storage, graph::Format format);
  // A 2D view of one mip level of one layer of `storage`, in `format` (of key.format's view
  // class): what a pass that reads or writes that level binds, so it samples, renders into or
  // stores to that level alone, and textureSize() is the level's. Made once, like view().
  [[nodiscard]] uint32_t levelView(const TextureKey& key, uint32_t storage, graph::Format format,
                                   int mip, int layer);
  // Everything handed out becomes free again (call before assigning a new plan's textures).
  void beginPlan();
  // The first texture that could not be created since beginPlan(), if any.
  [[nodiscard]] std::optional<TextureKey> failure() const { return failure_; }
  // Undoes everything since beginPlan(): the textures it created are deleted and the running
  // plan's are handed out to it again, so a plan that can't be allocated leaves it running.
  void abortPlan();
  // Deletes the textures that the last plan did not take.
  void trim();

  // Storage textures plus their views.
  [[nodiscard]] size_t liveTextures() const;
  [[nodiscard]] uint64_t allocations() const { return allocations_; }

 private:
  struct View {
    graph::Format format;
    int mip, layer;  // -1, -1: the whole storage (view()); else one level of one layer
    uint32_t texture;
  };
  [[nodiscard]] uint32_t viewOf(const TextureKey& key, uint32_t storage, graph::Format format,
                                int mip, int layer);
  struct Slot {
    uint32_t texture;
    bool used;
    std::vector<View> views;  // made by view() and levelView()
    bool usedBefore = false;  // `used` at the last beginPlan(), for abortPlan()
    bool fresh = false;       // created since the last beginPlan()
    size_t viewsBefore = 0;   // views at the last beginPlan()
  };
  static void deleteSlot(const Slot& s);

  std::map<TextureKey, std::vector<Slot>> slots_;
  uint64_t allocations_ = 0;
  std::optional<TextureKey> failure_;
};

}  // namespace fx::gl
