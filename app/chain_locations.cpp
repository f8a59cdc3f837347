#include "app/chain_locations.h"

#include <optional>
#include <string>
#include <tuple>

namespace fx::viewer {
namespace {

// One step from a value to a child: an object member's key or an array index.
struct Step {
  std::string key;
  size_t index = 0;
  bool isIndex = false;
};

// The value or key found at or last before the location, and its path from the root.
struct Hit {
  std::vector<Step> path;
  bool key = false;  // the member's key starts there, not its value
  SourceLoc at;
  bool found = false;
};

bool before(const SourceLoc& a, const SourceLoc& b) {  // a <= b, on one file
  return std::tie(a.line, a.col) <= std::tie(b.line, b.col);
}

void consider(const SourceLoc& at, bool key, const std::vector<Step>& path, const SourceLoc& loc,
              Hit* best) {
  if (at.line <= 0 || !before(at, loc) || (best->found && !before(best->at, at))) return;
  *best = {path, key, at, true};
}

void search(const json::Node& node, std::vector<Step>& path, const SourceLoc& loc, Hit* best) {
  if (!path.empty() && !path.back().isIndex) consider(node.keyLoc(), true, path, loc, best);
  consider(node.loc(), false, path, loc, best);
  size_t index = 0;
  for (const json::Node& child : node.children()) {
    path.push_back(node.isArray() ? Step{"", index++, true} : Step{child.key(), 0, false});
    search(child, path, loc, best);
    path.pop_back();
  }
}

std::optional<json::Node> child(const json::Node& node, const Step& step) {
  if (!step.isIndex) return node.find(step.key);
  if (node.isArray() && step.index < node.size()) return node.at(step.index);
  return std::nullopt;
}

}  // namespace

SourceLoc originalLoc(const SourceLoc& loc, const json::Document& written,
                      const json::Document& original, const std::vector<int>& origin) {
  if (loc.file != written.file() || loc.line <= 0) return loc;
  Hit hit;
  std::vector<Step> path;
  search(written.root(), path, loc, &hit);
  if (!hit.found) return {original.file(), 0, 0};
  // Entries move, come and go: the written entry i is the user's origin[i].
  if (hit.path.size() >= 2 && hit.path[0].key == "effects" && hit.path[1].isIndex) {
    const size_t i = hit.path[1].index;
    const int from = i < origin.size() ? origin[i] : -1;
    if (from < 0)
      hit.path.resize(1);
    else
      hit.path[1].index = size_t(from);
  }
  json::Node node = original.root();
  size_t depth = 0;
  for (; depth < hit.path.size(); ++depth) {
    std::optional<json::Node> next = child(node, hit.path[depth]);
    if (!next) break;
    node = *next;
  }
  return depth == hit.path.size() && hit.key ? node.keyLoc() : node.loc();
}

}  // namespace fx::viewer
