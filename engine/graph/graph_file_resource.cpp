// Resource descriptors of a graph file:
//   "bright": {"format": "rgba16f", "size": {"scale": 0.5}, "history": false}
//   "pyramid": {"format": "rgba16f", "size": {"scale": 0.5}, "levels": 6}
#include <string_view>

#include "engine/core/error_ids.h"
#include "engine/graph/graph_file_internal.h"
#include "engine/graph/plan.h"
#include "engine/graph/size_read.h"
#include "engine/graph/subresource.h"

namespace fx::graph::detail {
namespace {

using json::Collector;
using json::Node;

const std::vector<std::string_view> kResourceKeys = {"format", "size", "history", "levels",
                                                     "layers"};

}  // namespace

std::optional<ResourceDesc> readResource(const Node& member, Collector& c,
                                         std::vector<NameRef>& refs) {
  ResourceDesc r;
  r.name = member.key();
  r.loc = member.keyLoc();
  if (r.name.empty()) {
    c.add(member.keyError(ErrorId::graph_empty_name, "resource name must not be empty"));
    return std::nullopt;
  }
  if (!member.isObject()) {
    c.add(json::typeError(member, "a resource descriptor object"));
    return std::nullopt;
  }
  const std::string what = "resource '" + r.name + "'";
  const size_t before = c.errors().size();
  c.check(json::checkKeys(member, kResourceKeys, what));
  if (auto format = c.take(json::require(member, "format", what))) {
    if (auto index = c.take(json::getChoice(*format, allFormatNames(), "format")))
      r.format = Format(*index);
  }
  if (auto size = member.find("size")) {
    if (auto spec = c.take(readSize(*size, "size of " + what))) {
      r.size = *spec;
      if (auto of = size->find("of"))
        refs.push_back({spec->relativeTo, *of, "size of " + what + " is relative to"});
    }
  }
  if (auto history = c.take(json::getOr(member, "history", false))) r.history = *history;
  // Subresources: the compiler checks the level count against the resolved size.
  if (auto levels = member.find("levels"))
    if (auto n = c.take(json::getInt(*levels, 1, kMaxTextureLevels))) r.levels = *n;
  if (auto layers = member.find("layers"))
    if (auto n = c.take(json::getInt(*layers, 1, kMaxTextureLayers))) r.layers = *n;
  if (c.errors().size() != before) return std::nullopt;
  return r;
}

}  // namespace fx::graph::detail
