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
  void invalidate(const std::string& path);
  [[nodiscard]] size_t size() const { return textures_.size(); }

 private:
  std::map<std::string, uint32_t> textures_;  // key: path + colour space + mipmaps
};

}  // namespace fx::gl
