#include "engine/effect/chain_levels.h"

#include <cmath>
#include <map>

#include "engine/core/error_ids.h"
#include "engine/graph/subresource.h"

namespace fx::effect {
namespace {

// Where a resource's size comes from: `root`'s size halved (floor, at least 1) halvesX and
// halvesY times. Floor halvings compose (floor(floor(s / 2^a) / 2^b) = floor(s / 2^(a+b))), so
// two resources with one root are the same size at every viewport size exactly when their
// halvings are equal.
struct SizeChain {
  std::string root;
  int halvesX = 0, halvesY = 0;
};

// m where scale = 2^-m (m = 0 .. 30), else -1: a scale that is no whole number of halvings.
int halvings(double scale) {
  for (int m = 0; m <= 30; ++m)
    if (scale == std::ldexp(1.0, -m)) return m;
  return -1;
}

SizeChain sizeChain(const graph::Graph& g, std::string name) {
  SizeChain out;
  for (size_t hops = 0; hops <= g.resources.size(); ++hops) {
    const graph::ResourceDesc* r = nullptr;
    for (const graph::ResourceDesc& d : g.resources)
      if (d.name == name) r = &d;
    const graph::SizeSpec* z = r ? &r->size : nullptr;
    const int hx = z ? halvings(z->scaleX) : -1, hy = z ? halvings(z->scaleY) : -1;
    // A size of its own (absolute, another scale, or a name the graph lacks) is a root.
    if (!z || z->mode == graph::SizeSpec::Mode::absolute || hx < 0 || hy < 0) {
      out.root = name;
      return out;
    }
    out.halvesX += hx;
    out.halvesY += hy;
    if (z->mode == graph::SizeSpec::Mode::viewport) {
      out.root = "(viewport)";
      return out;
    }
    name = z->relativeTo;
  }
  out.root = "(a cycle)";  // the compiler reports it
  return out;
}

// What differs between the mip levels of a texture and its array layers.
struct LeafKind {
  std::string word;  // "level" or "layer"
  long limit;        // indices 0 .. limit - 1
  ErrorId indexId, sizeId;
  int halvingsPerIndex;  // leaf k is leaf 0 halved k times per axis (levels), or 0 times (layers)
};

LeafKind leafKind(bool layer) {
  if (layer)
    return {"layer", graph::kMaxTextureLayers, ErrorId::effect_layer_index,
            ErrorId::effect_layer_size, 0};
  return {"level", graph::kMaxTextureLevels, ErrorId::effect_level_index,
          ErrorId::effect_level_size, 1};
}

// One texture's writes in index order, each index in range and written once, none missing
// below the highest and none the effect's result; empty with errors added otherwise.
std::vector<const LevelWrite*> indexedLeaves(const std::string& texture,
                                             const std::vector<const LevelWrite*>& writes,
                                             const std::string& result, const LeafKind& kind,
                                             Errors& errors) {
  const size_t before = errors.size();
  std::vector<const LevelWrite*> leaves;
  for (const LevelWrite* w : writes) {
    const std::string what = "'" + w->resource + "' as " + kind.word + " " +
                             std::to_string(w->index) + " of '" + texture + "'";
    if (w->index < 0 || w->index >= kind.limit) {
      errors.push_back(
          makeError(kind.indexId, w->loc,
                    what + ": " + kind.word + "s are 0 to " + std::to_string(kind.limit - 1)));
      continue;
    }
    if (leaves.size() <= size_t(w->index)) leaves.resize(size_t(w->index) + 1, nullptr);
    if (const LevelWrite* other = leaves[size_t(w->index)])
      errors.push_back(
          makeError(kind.indexId, w->loc,
                    what + ": '" + other->resource + "' writes that " + kind.word + " already"));
    else
      leaves[size_t(w->index)] = w;
    if (w->resource == result)
      errors.push_back(makeError(ErrorId::effect_level_use, w->loc,
                                 what + " is the effect's result, which "
                                        "the next effect reads as a texture of its own"));
  }
  for (size_t k = 0; k < leaves.size(); ++k)
    if (!leaves[k])
      errors.push_back(makeError(kind.indexId, writes.front()->loc,
                                 kind.word + " " + std::to_string(k) + " of '" + texture +
                                     "' is written by no pass; its " + kind.word + "s 0 to " +
                                     std::to_string(leaves.size() - 1) + " must all be written"));
  if (errors.size() > before) return {};
  return leaves;
}

// Adds an error for each leaf whose size is not leaf 0's halved k * halvingsPerIndex times at
// every viewport size.
void checkLeafSizes(const graph::Graph& g, const std::string& texture,
                    const std::vector<const LevelWrite*>& leaves, const LeafKind& kind,
                    Errors& errors) {
  const SizeChain base = sizeChain(g, leaves[0]->resource);
  for (size_t k = 1; k < leaves.size(); ++k) {
    const SizeChain s = sizeChain(g, leaves[k]->resource);
    const int more = int(k) * kind.halvingsPerIndex;
    if (s.root == base.root && s.halvesX == base.halvesX + more && s.halvesY == base.halvesY + more)
      continue;
    const std::string what = "'" + leaves[k]->resource + "' as " + kind.word + " " +
                             std::to_string(k) + " of '" + texture + "' is not the size of " +
                             kind.word + " 0 ('" + leaves[0]->resource + "')";
    errors.push_back(makeError(
        kind.sizeId, leaves[k]->loc,
        kind.halvingsPerIndex == 0
            ? what + " at every viewport size; size its pass as layer 0's is sized (the same "
                     "\"size\", or {\"of\": SAMPLER} of another layer)"
            : what + " halved " + (k == 1 ? std::string("once") : std::to_string(k) + " times") +
                  " at every viewport size; size its pass by \"scale\" 0.5 "
                  "of the level above (or another whole number of halvings of what level 0 is "
                  "sized from)"));
  }
}

// One texture's levels or layers, in index order; empty with errors added where they do not
// make one.
std::vector<const LevelWrite*> leavesOf(const graph::Graph& g, const std::string& texture,
                                        const std::vector<const LevelWrite*>& writes,
                                        const std::string& result, Errors& errors) {
  const LeafKind kind = leafKind(writes.front()->layer);
  std::vector<const LevelWrite*> leaves = indexedLeaves(texture, writes, result, kind, errors);
  if (leaves.empty()) return {};
  const size_t before = errors.size();
  checkLeafSizes(g, texture, leaves, kind, errors);
  if (errors.size() > before) return {};
  return leaves;
}

}  // namespace

Status packLevels(ExpandedChain& chain, const std::vector<LevelWrite>& writes,
                  const std::string& result) {
  graph::Graph& g = chain.graph;
  std::vector<std::string> order;  // textures in the order of their first write
  std::map<std::string, std::vector<const LevelWrite*>> byTexture;
  for (const LevelWrite& w : writes) {
    if (!byTexture.count(w.texture)) order.push_back(w.texture);
    byTexture[w.texture].push_back(&w);
  }
  Errors errors;
  std::map<std::string, std::string> rename;  // output -> its level's (layer's) name
  struct Packed {
    std::string texture;
    int count;
    bool layer;
  };
  std::map<std::string, Packed> base;  // level (layer) 0's output -> its texture
  for (const std::string& texture : order) {
    const std::vector<const LevelWrite*> leaves =
        leavesOf(g, texture, byTexture[texture], result, errors);
    if (leaves.size() < 2) continue;  // one level or layer: an ordinary texture
    const int count = int(leaves.size());
    const bool layer = leaves[0]->layer;
    for (int k = 0; k < count; ++k)
      rename[leaves[size_t(k)]->resource] = layer ? graph::subresourceName(texture, 1, count, k, 0)
                                                  : graph::subresourceName(texture, count, 1, 0, k);
    base[leaves[0]->resource] = {texture, count, layer};
  }
  if (!errors.empty()) return errors;

  std::vector<graph::ResourceDesc> resources;
  for (graph::ResourceDesc& r : g.resources) {
    if (auto it = base.find(r.name); it != base.end()) {
      r.name = it->second.texture;
      if (it->second.layer) {
        r.layers = it->second.count;  // every layer is layer 0's size: nothing past a chain
      } else {
        r.levels = it->second.count;
        // The chain does not know its size yet: at one too small for every level, the levels
        // past 1x1 are 1x1 textures of their own (graph.h), as the separate textures were.
        r.levelsPastChain = true;
      }
      resources.push_back(std::move(r));
    } else if (!rename.count(r.name)) {
      resources.push_back(std::move(r));
    }
  }
  g.resources = std::move(resources);
  auto renamed = [&](std::string& name) {
    if (auto it = rename.find(name); it != rename.end()) name = it->second;
  };
  for (graph::ResourceDesc& r : g.resources)
    if (r.size.mode == graph::SizeSpec::Mode::relative) renamed(r.size.relativeTo);
  for (graph::PassDesc& p : g.passes)
    for (auto* list : {&p.reads, &p.writes, &p.modifies})
      for (std::string& name : *list) renamed(name);
  for (std::string& name : g.outputs) renamed(name);
  for (PassProgram& prog : chain.programs) {
    renamed(prog.output);
    for (SamplerBinding& b : prog.samplers) renamed(b.resource);
  }
  return Ok{};
}

}  // namespace fx::effect
