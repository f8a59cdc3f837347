#include "engine/effect/chain_load.h"

#include <utility>

#include "engine/effect/chain_file.h"
#include "engine/effect/library.h"

namespace fx::effect {

ChainSource ChainSource::file(std::string path) { return {std::move(path), {}, {}}; }

ChainSource ChainSource::text(std::string text, std::string path) {
  return {std::move(path), std::move(text), {}};
}

ChainSource ChainSource::document(json::Document doc) {
  std::string path = doc.file();
  return {std::move(path), {}, std::move(doc)};
}

Result<json::Document> ChainSource::load() const {
  if (doc_) return *doc_;
  if (text_) return json::Document::parse(*text_, path_);
  return json::Document::load(path_);
}

Result<Chain> readChain(const ChainSource& source) {
  auto doc = source.load();
  if (!doc) return doc.errors();
  return parseChain(doc.value());
}

Result<ExpandedChain> resolveAndExpand(Chain chain, const std::vector<std::string>& searchPath,
                                       const ExpandOptions& options) {
  std::vector<std::string> dirs = chain.effectPath;
  dirs.insert(dirs.end(), searchPath.begin(), searchPath.end());
  EffectLibrary library(dirs);
  std::vector<Warning> warnings;
  if (Status st = resolveChain(chain, library, &warnings); !st) return st.errors();
  auto out = expandChain(chain, library, options);
  if (out) out->warnings.insert(out->warnings.begin(), warnings.begin(), warnings.end());
  return out;
}

Result<ExpandedChain> loadAndExpandChain(const ChainSource& source,
                                         const std::vector<std::string>& searchPath,
                                         const ExpandOptions& options) {
  auto chain = readChain(source);
  if (!chain) return chain.errors();
  return resolveAndExpand(std::move(chain.value()), searchPath, options);
}

Result<ExpandedChain> loadAndExpandChain(const std::string& path,
                                         const std::vector<std::string>& searchPath,
                                         const ExpandOptions& options) {
  return loadAndExpandChain(ChainSource::file(path), searchPath, options);
}

}  // namespace fx::effect
