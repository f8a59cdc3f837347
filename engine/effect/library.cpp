#include "engine/effect/library.h"
#include "engine/core/error_ids.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "engine/core/names.h"
#include "engine/effect/effect_file.h"

namespace fx::effect {

namespace fs = std::filesystem;

namespace {

// The folders of `path`, each once: "effects" and the source tree's "/src/effects" are often
// the same folder, which the message would otherwise list twice.
std::vector<std::string> distinctFolders(const std::vector<std::string>& path) {
  std::vector<std::string> out;
  std::vector<fs::path> seen;
  for (const std::string& dir : path) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(dir, ec);
    if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) continue;
    seen.push_back(canonical);
    out.push_back(dir);
  }
  return out;
}

}  // namespace

Result<const EffectDesc*> EffectLibrary::find(const std::string& name,
                                              const SourceLoc& requestedAt) {
  if (auto it = cache_.find(name); it != cache_.end()) return &it->second;
  for (const std::string& dir : searchPath_) {
    const fs::path file = fs::path(dir) / name / "effect.json";
    if (!fs::is_regular_file(file)) continue;
    auto effect = loadEffectFile(file.lexically_normal().generic_string(), name);
    if (!effect) return effect.errors();
    return &cache_.emplace(name, std::move(effect.value())).first->second;
  }
  return makeError(ErrorId::effect_unknown, requestedAt,
                   "unknown effect '" + name + "'" + didYouMean(name, available()) +
                       " (search path: " + joinNames(distinctFolders(searchPath_)) + ")");
}

std::vector<std::string> EffectLibrary::available() const {
  std::vector<std::string> names;
  for (const std::string& dir : searchPath_) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_directory() && fs::is_regular_file(entry.path() / "effect.json"))
        names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<std::string> defaultEffectPath() {
  std::vector<std::string> path;
  if (const char* env = std::getenv("FXGRAPH_EFFECT_PATH")) {
    std::istringstream in(env);
    for (std::string dir; std::getline(in, dir, ':');)
      if (!dir.empty()) path.push_back(dir);
    return path;
  }
  if (fs::is_directory("effects")) path.push_back("effects");
#ifdef FXGRAPH_SOURCE_DIR
  path.push_back(std::string(FXGRAPH_SOURCE_DIR) + "/effects");
#endif
  return path;
}

}  // namespace fx::effect
