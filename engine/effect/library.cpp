#include "engine/effect/library.h"
#include "engine/core/error_ids.h"
#include "engine/core/error_text.h"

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
    std::error_code ec;  // a name too long for the file system is no effect, not an exception
    if (!fs::is_regular_file(file, ec)) continue;
    auto effect = loadEffectFile(file.lexically_normal().generic_string(), name);
    if (!effect) return effect.errors();
    return &cache_.emplace(name, std::move(effect.value())).first->second;
  }
  return makeError(ErrorId::effect_unknown, requestedAt,
                   "unknown effect " + quoteValue(name) + didYouMean(name, available()) +
                       " (search path: " + joinNames(distinctFolders(searchPath_)) + ")");
}

std::vector<std::string> EffectLibrary::available() const {
  std::vector<std::string> names;
  for (const std::string& dir : searchPath_) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory(ec) && fs::is_regular_file(it->path() / "effect.json", ec))
        names.push_back(it->path().filename().string());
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
  std::error_code ec;
  if (fs::is_directory("effects", ec)) path.push_back("effects");
#ifdef FXGRAPH_SOURCE_DIR
  path.push_back(std::string(FXGRAPH_SOURCE_DIR) + "/effects");
#endif
  return path;
}

}  // namespace fx::effect
