// Linked programs cached by their complete source, with every active uniform's location looked
// up once at link time. A hot reload that produces the same source compiles nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>

#include "engine/core/error.h"

namespace fx::gl {

struct CachedProgram {
  uint32_t id = 0;
  std::unordered_map<std::string, int> uniforms;  // "name" and "name[0]" for arrays

  // -1 when the program has no such active uniform (unused ones are optimised away).
  [[nodiscard]] int location(const std::string& name) const;
};

class ProgramCache {
 public:
  ProgramCache() = default;
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;
  ~ProgramCache();

  // `compute` selects a compute shader; otherwise `source` is a fragment shader drawn with the
  // full-screen triangle. On failure, `rawLog` gets the driver's log for mapping.
  [[nodiscard]] Result<const CachedProgram*> get(const std::string& source, bool compute,
                                                 const std::string& name, std::string* rawLog);

  // Deletes programs not returned by get() since the last call (after a reload).
  void trimUnused();

  [[nodiscard]] size_t size() const { return programs_.size(); }
  [[nodiscard]] uint64_t compiles() const { return compiles_; }

 private:
  struct Entry {
    std::unique_ptr<CachedProgram> program;
    bool used = false;
  };
  std::unordered_map<std::string, Entry> programs_;  // key: mode + source
  uint64_t compiles_ = 0;
};

}  // namespace fx::gl
