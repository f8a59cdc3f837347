// The one way from a chain to its expansion: read (parse), resolve against the effect library,
// expand. The chain comes from a file or from memory (the viewer's edited model, a test's text);
// either way its errors name the source's path at the line of the source's text.
//
//   auto chain = fx::effect::loadAndExpandChain(fx::effect::ChainSource::text(text, path),
//                                               fx::effect::defaultEffectPath());
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/effect/chain.h"
#include "engine/effect/chain_expand.h"
#include "engine/effect/program.h"

namespace fx::effect {

// Where a chain comes from. Its path names it in errors, and its folder is where the chain's
// relative paths ("scene", "input", "effect_path", file parameters) start, also when the chain
// is held in memory and never read from that path.
class ChainSource {
 public:
  ChainSource() = default;
  // A chain file on disk, read on every load (hot reload reads it again).
  [[nodiscard]] static ChainSource file(std::string path);
  // JSON text, as if read from `path`.
  [[nodiscard]] static ChainSource text(std::string text, std::string path);
  // A parsed document; its file() is the path.
  [[nodiscard]] static ChainSource document(json::Document doc);

  [[nodiscard]] const std::string& path() const { return path_; }
  // The chain's JSON: the document held, the text parsed, or the file read.
  [[nodiscard]] Result<json::Document> load() const;

 private:
  ChainSource(std::string path, std::optional<std::string> text, std::optional<json::Document> doc)
      : path_(std::move(path)), text_(std::move(text)), doc_(std::move(doc)) {}

  std::string path_;
  std::optional<std::string> text_;
  std::optional<json::Document> doc_;
};

// The source's chain, parsed but not resolved: for callers that need its "scene" or "input"
// before they expand it (the scene pass and the masks depend on the scene).
[[nodiscard]] Result<Chain> readChain(const ChainSource& source);

// Resolves a read chain against its own effect folders, then `searchPath`, and expands it.
// Parameters clamped into range are the result's warnings.
[[nodiscard]] Result<ExpandedChain> resolveAndExpand(Chain chain,
                                                     const std::vector<std::string>& searchPath,
                                                     const ExpandOptions& options = {});

// readChain() then resolveAndExpand().
[[nodiscard]] Result<ExpandedChain> loadAndExpandChain(const ChainSource& source,
                                                       const std::vector<std::string>& searchPath,
                                                       const ExpandOptions& options = {});
// The same for a chain file.
[[nodiscard]] Result<ExpandedChain> loadAndExpandChain(const std::string& path,
                                                       const std::vector<std::string>& searchPath,
                                                       const ExpandOptions& options = {});

}  // namespace fx::effect
