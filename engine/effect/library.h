// The effect search path: an effect NAME is the first DIR/NAME/effect.json found.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/effect/effect.h"

namespace fx::effect {

class EffectLibrary {
 public:
  explicit EffectLibrary(std::vector<std::string> searchPath)
      : searchPath_(std::move(searchPath)) {}

  // Loads (once) and returns the effect; errors locate the effect file, or `requestedAt` when
  // no folder on the path has it.
  [[nodiscard]] Result<const EffectDesc*> find(const std::string& name,
                                               const SourceLoc& requestedAt);

  // Every effect name on the search path, sorted; for suggestions and the viewer's list.
  [[nodiscard]] std::vector<std::string> available() const;

  // The folders searched, in order (shaders may come from any of them: glsl_source.h).
  [[nodiscard]] const std::vector<std::string>& searchPath() const { return searchPath_; }

  // Forgets loaded effects, so the next find() reads the files again (hot reload).
  void clear() { cache_.clear(); }

 private:
  std::vector<std::string> searchPath_;
  std::map<std::string, EffectDesc> cache_;
};

// FXGRAPH_EFFECT_PATH (colon-separated) if set, else the `effects/` folder next to the working
// directory or the executable's source tree.
[[nodiscard]] std::vector<std::string> defaultEffectPath();

}  // namespace fx::effect
