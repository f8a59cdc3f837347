// The chain being edited: plain data plus the edits the chain panel makes. No window, no GL, so
// tests/viewer checks every edit. The renderer reads the edits from memory (document()), and
// userLoc() takes that document's locations back to the user's file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/effect/chain.h"
#include "engine/effect/library.h"

namespace fx::viewer {

class ChainModel {
 public:
  explicit ChainModel(std::vector<std::string> searchPath) : library_(std::move(searchPath)) {}

  // Loads and resolves `path` (typed parameter values). On failure the model is unchanged.
  [[nodiscard]] Status load(const std::string& path);
  // Writes the chain to `path` (stable formatting); the model's own file stays the same.
  [[nodiscard]] Status save(const std::string& path);
  // The chain as save() would write it to file(), parsed with file() as its path: what the
  // renderer loads, with nothing written to disk.
  [[nodiscard]] Result<json::Document> document();
  // A location in a document() (the one the location came from) in the user's file as last
  // loaded or saved (chain_locations.h); other files' locations are returned as they are.
  [[nodiscard]] SourceLoc userLoc(const SourceLoc& loc, const json::Document& written) const;

  // Edits. Indices out of range do nothing and return false.
  [[nodiscard]] Status add(const std::string& effect, int at = -1);  // -1: the end
  bool remove(int index);
  bool move(int from, int to);
  bool duplicate(int index);  // the copy goes right after the original, with its own name
  bool setEnabled(int index, bool enabled);
  bool setMask(int index, const std::string& mask);        // clears an area (the two are exclusive)
  bool setArea(int index, const effect::ChainArea& area);  // clears a mask
  bool setParam(int index, const std::string& param, const effect::ParamValue& value);
  bool resetParam(int index, const std::string& param);

  // The value in effect: the override, else the declared default. Null when unknown.
  [[nodiscard]] const effect::ParamValue* param(int index, const std::string& name);
  [[nodiscard]] const effect::EffectDesc* effectOf(int index);

  [[nodiscard]] const effect::Chain& chain() const { return chain_; }
  [[nodiscard]] int size() const { return int(chain_.entries.size()); }
  [[nodiscard]] const std::string& file() const { return chain_.file; }
  [[nodiscard]] effect::EffectLibrary& library() { return library_; }
  [[nodiscard]] std::vector<std::string> available() const { return library_.available(); }
  [[nodiscard]] const std::string& description() const { return description_; }

  // Bumped by every edit; the viewer re-applies the chain when it changes.
  [[nodiscard]] int revision() const { return revision_; }

 private:
  // Whether an edit needs a prepare is decided by the expansion (effect::sameStructure).
  void edited() { ++revision_; }
  [[nodiscard]] bool valid(int index) const { return index >= 0 && index < size(); }
  [[nodiscard]] std::string uniqueName(const std::string& base) const;

  // The file now reads as the model: its lines are document()'s.
  void rebase();

  effect::EffectLibrary library_;
  effect::Chain chain_;
  std::string description_;
  int revision_ = 0;
  std::optional<json::Document> source_;  // the user's file as last loaded or saved
  std::vector<int> origin_;  // per entry: its index in source_'s "effects"; -1 added since
};

}  // namespace fx::viewer
