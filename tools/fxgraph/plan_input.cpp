#include "tools/fxgraph/plan_input.h"

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/library.h"
#include "engine/graph/graph_file.h"

namespace fx::cli {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

InputKind detectInputKind(const json::Document& doc) {
  if (endsWith(doc.file(), ".chain.json")) return InputKind::chain;
  const json::Node root = doc.root();
  if (root.find("effects") && !root.find("passes")) return InputKind::chain;
  return InputKind::graph;
}

Result<graph::Graph> loadGraphInput(const std::string& path) {
  Result<json::Document> doc = json::Document::load(path);
  if (!doc) return doc.errors();
  switch (detectInputKind(doc.value())) {
    case InputKind::graph: return graph::graphFromDocument(doc.value());
    case InputKind::chain: {
      // A chain with a scene plans its scene pass too, as `render` runs it.
      effect::ExpandOptions options;
      if (auto c = effect::loadChainFile(path)) options.scenePass = !c->scene.empty();
      auto chain = effect::loadAndExpandChain(path, effect::defaultEffectPath(), options);
      if (!chain) return chain.errors();
      return std::move(chain->graph);
    }
  }
  return doc->root().error("unrecognised input file");
}

}  // namespace fx::cli
