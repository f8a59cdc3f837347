#include "engine/graph/subresource.h"

#include <algorithm>

namespace fx::graph {
namespace {

// Parses `.WORD[digits]` ending at `end` (exclusive), moving `end` to the dot. Returns the index,
// or -1 when the text before `end` is not of that form.
int trailingIndex(std::string_view name, size_t& end, std::string_view word) {
  if (end < word.size() + 4 || name[end - 1] != ']') return -1;
  const size_t close = end - 1;
  size_t open = close;
  while (open > 0 && name[open - 1] >= '0' && name[open - 1] <= '9') --open;
  const size_t digits = close - open;
  if (digits == 0 || digits > 6 || open == 0 || name[open - 1] != '[') return -1;
  if (digits > 1 && name[open] == '0') return -1;
  const size_t dot = open - 1 - word.size() - 1;
  if (open - 1 < word.size() + 1 || name.substr(dot + 1, word.size()) != word || name[dot] != '.')
    return -1;
  int value = 0;
  for (size_t i = open; i < close; ++i) value = value * 10 + (name[i] - '0');
  end = dot;
  return value;
}

}  // namespace

std::optional<SubresourceName> parseSubresourceName(std::string_view name) {
  SubresourceName out;
  size_t end = name.size();
  out.mip = trailingIndex(name, end, "mip");
  out.layer = trailingIndex(name, end, "layer");
  if ((out.mip < 0 && out.layer < 0) || end == 0) return std::nullopt;
  out.base = name.substr(0, end);
  return out;
}

std::string subresourceName(std::string_view base, int levels, int layers, int layer, int mip) {
  std::string out(base);
  if (layers > 1) out += ".layer[" + std::to_string(layer) + "]";
  if (levels > 1) out += ".mip[" + std::to_string(mip) + "]";
  return out;
}

std::optional<LeafProblem> leafProblem(const SubresourceName& leaf, int levels, int layers) {
  const std::string base = "'" + std::string(leaf.base) + "'";
  auto none = [&](const char* what, const char* key) {
    return LeafProblem{
        ErrorId::graph_subresource_none,
        base + " declares no " + what + "; give it \"" + key + "\": N to address them"};
  };
  if (leaf.mip >= 0 && levels <= 1) return none("mip levels", "levels");
  if (leaf.layer >= 0 && layers <= 1) return none("array layers", "layers");
  auto range = [&](const char* what, int index, int count) {
    return LeafProblem{ErrorId::graph_subresource_index,
                       base + " has " + std::to_string(count) + " " + what + " (0 to " +
                           std::to_string(count - 1) + "), not " + std::to_string(index)};
  };
  if (leaf.layer >= layers) return range("array layers", leaf.layer, layers);
  if (leaf.mip >= levels) return range("mip levels", leaf.mip, levels);
  if ((leaf.layer < 0 && layers > 1) || (leaf.mip < 0 && levels > 1))
    return LeafProblem{ErrorId::graph_subresource_index,
                       base + " has " + std::to_string(layers) + " array layers of " +
                           std::to_string(levels) + " mip levels; name one level of one layer, " +
                           subresourceName(leaf.base, levels, layers, 0, 0)};
  return std::nullopt;
}

bool hasLeaves(const ResourceDesc& r) {
  return (r.levels > 1 || r.layers > 1) && !r.imported && !r.history && !r.mips && r.levels >= 1 &&
         r.levels <= kMaxTextureLevels && r.layers >= 1 && r.layers <= kMaxTextureLayers;
}

ResourceId leafResourceId(const Graph& g, std::string_view name) {
  const std::optional<SubresourceName> leaf = parseSubresourceName(name);
  if (!leaf) return {};
  int index = int(g.resources.size());
  for (const ResourceDesc& r : g.resources) {
    if (!hasLeaves(r) || r.name.empty()) continue;
    if (r.name == leaf->base) {
      if (leafProblem(*leaf, r.levels, r.layers)) return {};
      return ResourceId{index + std::max(0, leaf->layer) * r.levels + std::max(0, leaf->mip)};
    }
    index += r.levels * r.layers;
  }
  return {};
}

int fullMipLevels(int width, int height) {
  int levels = 1;
  for (int s = std::max(width, height); s > 1; s /= 2) ++levels;
  return levels;
}

}  // namespace fx::graph
