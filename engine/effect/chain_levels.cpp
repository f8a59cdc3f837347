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

// One texture's levels, in level order; empty with errors added where they do not make one.
std::vector<const LevelWrite*> levelsOf(const graph::Graph& g, const std::string& texture,
                                        const std::vector<const LevelWrite*>& writes,
                                        const std::string& result, Errors& errors) {
  const size_t before = errors.size();
  std::vector<const LevelWrite*> levels;
  for (const LevelWrite* w : writes) {
    const std::string what = "'" + w->resource + "' as level " + std::to_string(w->level);
    if (w->level < 0 || w->level >= graph::kMaxTextureLevels) {
      errors.push_back(makeError(ErrorId::effect_level_index, w->loc,
                                 what + " of '" + texture + "': levels are 0 to " +
                                     std::to_string(graph::kMaxTextureLevels - 1)));
      continue;
    }
    if (levels.size() <= size_t(w->level)) levels.resize(size_t(w->level) + 1, nullptr);
    if (const LevelWrite* other = levels[size_t(w->level)])
      errors.push_back(makeError(
          ErrorId::effect_level_index, w->loc,
          what + " of '" + texture + "': '" + other->resource + "' writes that level already"));
    else
      levels[size_t(w->level)] = w;
    if (w->resource == result)
      errors.push_back(makeError(ErrorId::effect_level_use, w->loc,
                                 what + " of '" + texture +
                                     "' is the effect's result, which "
                                     "the next effect reads as a texture of its own"));
  }
  for (size_t k = 0; k < levels.size(); ++k)
    if (!levels[k])
      errors.push_back(makeError(ErrorId::effect_level_index, writes.front()->loc,
                                 "level " + std::to_string(k) + " of '" + texture +
                                     "' is written by no pass; its levels 0 to " +
                                     std::to_string(levels.size() - 1) + " must all be written"));
  if (errors.size() > before) return {};
  const SizeChain base = sizeChain(g, levels[0]->resource);
  for (size_t k = 1; k < levels.size(); ++k) {
    const SizeChain s = sizeChain(g, levels[k]->resource);
    if (s.root != base.root || s.halvesX != base.halvesX + int(k) ||
        s.halvesY != base.halvesY + int(k))
      errors.push_back(makeError(
          ErrorId::effect_level_size, levels[k]->loc,
          "'" + levels[k]->resource + "' as level " + std::to_string(k) + " of '" + texture +
              "' is not the size of level 0 ('" + levels[0]->resource + "') halved " +
              (k == 1 ? std::string("once") : std::to_string(k) + " times") +
              " at every viewport size; size its pass by \"scale\" 0.5 "
              "of the level above (or another whole number of halvings of what level 0 is "
              "sized from)"));
  }
  if (errors.size() > before) return {};
  return levels;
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
  std::map<std::string, std::string> rename;                // level resource -> the level's name
  std::map<std::string, std::pair<std::string, int>> base;  // level 0 -> texture, levels
  for (const std::string& texture : order) {
    const std::vector<const LevelWrite*> levels =
        levelsOf(g, texture, byTexture[texture], result, errors);
    if (levels.size() < 2) continue;  // one level: an ordinary texture
    const int count = int(levels.size());
    for (int k = 0; k < count; ++k)
      rename[levels[size_t(k)]->resource] = graph::subresourceName(texture, count, 1, 0, k);
    base[levels[0]->resource] = {texture, count};
  }
  if (!errors.empty()) return errors;

  std::vector<graph::ResourceDesc> resources;
  for (graph::ResourceDesc& r : g.resources) {
    if (auto it = base.find(r.name); it != base.end()) {
      r.name = it->second.first;
      r.levels = it->second.second;
      // The chain does not know its size yet: at one too small for every level, the levels
      // past 1x1 are 1x1 textures of their own (graph.h), as the separate textures were.
      r.levelsPastChain = true;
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
