// Subresources in the compiler (docs/compiler.md, "Subresources").
//
// A texture that declares `levels` or `layers` above 1 gets one leaf resource per level and layer
// (`pyramid.mip[2]`), each with its own writer, versions, ordering and culling, so a pass that
// writes level k from level k-1 is ordered, kept or culled like any other. The texture itself is
// the unit of allocation: its lifetime spans its leaves', and the leaves share its physical
// texture. A pass that names the texture whole reads (or writes, or modifies) every leaf, so the
// ordering phases see only leaves; the plan keeps the names as written.
#include <algorithm>

#include "engine/graph/compile_state.h"
#include "engine/graph/subresource.h"

namespace fx::graph::detail {
namespace {

// A declared count the compiler can allocate (graph::hasLeaves), else the reason it cannot.
bool countsValid(CompileState& s, const ResourceDesc& r) {
  if (r.imported || r.history || r.mips) {
    s.error(
        ErrorId::graph_subresource_kind, r.loc,
        "resource " + quoted(r.name) + " declares levels or layers but is " +
            (r.imported  ? "imported, and imports are allocated outside the graph"
             : r.history ? "history, whose two textures are last frame's and this frame's"
                         : "a mipmapped chain input, whose levels are rebuilt after each write"));
    return false;
  }
  if (r.levels >= 1 && r.levels <= kMaxTextureLevels && r.layers >= 1 &&
      r.layers <= kMaxTextureLayers)
    return hasLeaves(r);
  s.error(ErrorId::graph_subresource_count, r.loc,
          "resource " + quoted(r.name) + " declares " + std::to_string(r.levels) + " levels and " +
              std::to_string(r.layers) + " layers; levels must be 1 to " +
              std::to_string(kMaxTextureLevels) + " and layers 1 to " +
              std::to_string(kMaxTextureLayers));
  return false;
}

bool contains(const std::vector<int>& ids, int r) {
  return std::find(ids.begin(), ids.end(), r) != ids.end();
}

}  // namespace

void declareLeaves(CompileState& s) {
  const int declared = s.resourceCount();
  std::vector<int> textures;
  for (int r = 0; r < declared; ++r) {
    const ResourceDesc& res = *s.resources[size_t(r)];
    if (res.levels == 1 && res.layers == 1) continue;
    if (res.name.empty() || s.resourceIndex.find(res.name) != r) continue;  // reported already
    if (countsValid(s, res)) textures.push_back(r);
  }
  if (textures.empty()) return;
  s.subresourced = true;
  std::vector<std::pair<int, int>> parents;  // (leaf index, texture)
  for (int t : textures) {
    const ResourceDesc& tex = *s.resources[size_t(t)];
    for (int layer = 0; layer < tex.layers; ++layer)
      for (int mip = 0; mip < tex.levels; ++mip) {
        ResourceDesc& leaf = s.leaves.emplace_back();
        leaf.name = subresourceName(tex.name, tex.levels, tex.layers, layer, mip);
        leaf.format = tex.format;
        // GL's level sizes, max(1, floor(side / 2^k)): the size rule of relative scales, and
        // 2^-k is exact in binary.
        leaf.size.mode = SizeSpec::Mode::relative;
        leaf.size.scaleX = leaf.size.scaleY = 1.0 / double(1 << mip);
        leaf.size.relativeTo = tex.name;
        leaf.size.relativeLoc = tex.loc;
        leaf.loc = tex.loc;
        parents.emplace_back(int(s.resources.size()), t);
        s.resourceIndex.insert(leaf.name, int(s.resources.size()));
        s.resources.push_back(&leaf);
      }
  }
  s.firstLeaf.assign(s.resources.size(), -1);
  s.parentOf.assign(s.resources.size(), -1);
  for (auto [leaf, t] : parents) {
    s.parentOf[size_t(leaf)] = t;
    if (s.firstLeaf[size_t(t)] < 0) s.firstLeaf[size_t(t)] = leaf;
  }
}

void expandWholeAccess(CompileState& s, int p) {
  if (!s.subresourced) return;
  auto expand = [&](std::vector<int>& ids, std::vector<std::vector<int>>& written) {
    if (std::none_of(ids.begin(), ids.end(), [&](int r) { return s.leafCount(r) > 0; })) return;
    if (written.empty()) written.resize(size_t(s.passCount()));
    written[size_t(p)] = ids;
    std::vector<int> leaves;
    auto add = [&](int r) {
      if (!contains(leaves, r)) leaves.push_back(r);  // naming a level and its texture is no error
    };
    for (int r : written[size_t(p)]) {
      const int n = s.leafCount(r);
      if (n == 0) add(r);
      for (int k = 0; k < n; ++k) add(s.firstLeaf[size_t(r)] + k);
    }
    ids = std::move(leaves);
  };
  expand(s.passReads[size_t(p)], s.writtenReads);
  expand(s.passWrites[size_t(p)], s.writtenWrites);
  expand(s.passModifies[size_t(p)], s.writtenModifies);
}

bool reportUnknownLeaf(CompileState& s, const PassDesc& pass, const char* verb,
                       const std::string& name) {
  const std::optional<SubresourceName> leaf = parseSubresourceName(name);
  if (!leaf) return false;
  const int base = s.resourceIndex.find(leaf->base);
  if (base < 0) return false;
  const ResourceDesc& tex = *s.resources[size_t(base)];
  if (std::optional<LeafProblem> problem = leafProblem(*leaf, tex.levels, tex.layers))
    s.error(
        problem->id, pass.loc,
        "pass " + quoted(pass.name) + " " + verb + " " + quoted(name) + ", but " + problem->text);
  return true;  // else a leaf of a texture whose counts were reported as invalid
}

bool reportMixedWriters(CompileState& s, int p, int other, int leaf) {
  if (!s.subresourced || s.parentOf[size_t(leaf)] < 0) return false;
  const int tex = s.parentOf[size_t(leaf)];
  auto whole = [&](int q) {
    return !s.writtenWrites.empty() && contains(s.writtenWrites[size_t(q)], tex);
  };
  const bool wholeHere = whole(p), wholeThere = whole(other);
  if (!wholeHere && !wholeThere) return false;  // two writers of one level: the usual error
  // Once per pair of passes and texture: at the first leaf both write.
  for (int l = s.firstLeaf[size_t(tex)]; l < leaf; ++l)
    if (s.writer[size_t(l)] == other && contains(s.passWrites[size_t(p)], l)) return true;
  const PassDesc& here = s.graph->passes[size_t(p)];
  const std::string& name = s.resources[size_t(tex)]->name;
  const std::string wholeWriter = quoted(s.graph->passes[size_t(wholeThere ? other : p)].name);
  const std::string levelWriter = quoted(s.graph->passes[size_t(wholeThere ? p : other)].name);
  s.error(ErrorId::graph_subresource_mixed, here.loc,
          "texture " + quoted(name) + " is written whole by " + wholeWriter + " and in part by " +
              levelWriter + " (" + quoted(s.resources[size_t(leaf)]->name) +
              "), and nothing orders the two writes; if " + levelWriter +
              " updates a level after the whole texture is written, list the level in its "
              "\"modifies\"");
  return true;
}

void checkLevelCounts(CompileState& s) {
  if (!s.subresourced) return;
  for (int r = 0; r < s.resourceCount(); ++r) {
    if (s.firstLeaf[size_t(r)] < 0 || s.width[size_t(r)] == 0) continue;
    const ResourceDesc& tex = *s.resources[size_t(r)];
    const int full = fullMipLevels(s.width[size_t(r)], s.height[size_t(r)]);
    if (tex.levels > full && (!tex.levelsPastChain || tex.layers > 1))
      s.error(ErrorId::graph_subresource_count, tex.loc,
              "resource " + quoted(tex.name) + " declares " + std::to_string(tex.levels) +
                  " mip levels, but its size " + std::to_string(s.width[size_t(r)]) + "x" +
                  std::to_string(s.height[size_t(r)]) + " has " + std::to_string(full) +
                  " (down to 1x1)");
  }
}

void spanLeaves(Plan& plan) {
  for (PlanResource& tex : plan.resources)
    for (int k = 0; k < tex.childCount(); ++k) {
      const PlanResource& leaf = plan.resources[size_t(tex.firstChild + k)];
      if (leaf.first < 0) continue;
      tex.first = tex.first < 0 ? leaf.first : std::min(tex.first, leaf.first);
      tex.last = std::max(tex.last, leaf.last);
    }
}

void placeLeaves(Plan& plan) {
  for (const PlanResource& tex : plan.resources)
    for (int k = 0; k < tex.childCount(); ++k) {
      PlanResource& leaf = plan.resources[size_t(tex.firstChild + k)];
      if (!leaf.culled) leaf.physical = tex.physical;
    }
}

}  // namespace fx::graph::detail
