// Textures that effects read from files: PNG/HDR/PFM images as 2D textures and .cube LUTs as
// real 3D textures. Loaded once per path; invalidate() forgets one for hot reload.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "engine/core/error.h"
#include "engine/effect/program.h"

namespace fx::gl {

class TextureAssets {
 public:
  TextureAssets() = default;
  TextureAssets(const TextureAssets&) = delete;
  TextureAssets& operator=(const TextureAssets&) = delete;
  ~TextureAssets();

  [[nodiscard]] Result<uint32_t> get(const effect::TextureAsset& asset);
  // The DOMAIN_MIN/DOMAIN_MAX of a .cube texture that get() returned; null for other textures.
  struct LutDomain {
    float min[3] = {0, 0, 0}, max[3] = {1, 1, 1};
  };
  [[nodiscard]] const LutDomain* lutDomain(uint32_t texture) const;
  void invalidate(const std::string& path);
  // Deletes textures not returned by get() since the last call: after a reload, those of
  // paths the chain no longer names (else every path ever tried would stay resident).
  void trimUnused();
  [[nodiscard]] size_t size() const { return textures_.size(); }

 private:
  std::map<std::string, uint32_t> textures_;  // key: path + colour space + mipmaps
  std::map<uint32_t, bool> used_;             // by texture: returned since the last trim
  std::map<uint32_t, LutDomain> domains_;     // by texture, for LUTs
};

}  // namespace fx::gl
