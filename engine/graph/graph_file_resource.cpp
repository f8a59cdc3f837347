// Resource descriptors of a graph file:
//   "bright": {"format": "rgba16f", "size": {"scale": 0.5}, "history": false}
#include <string_view>

#include "engine/graph/graph_file_internal.h"
#include "engine/graph/plan.h"

namespace fx::graph::detail {
namespace {

using json::Collector;
using json::Node;

const std::vector<std::string_view> kResourceKeys = {"format", "size", "history"};
const std::vector<std::string_view> kSizeKeys = {"scale", "of", "width", "height"};

std::vector<std::string_view> formatNames() {
  int count = 0;
  const std::string_view* names = allFormatNames(&count);
  return std::vector<std::string_view>(names, names + count);
}

Result<double> positiveScale(const Node& node) {
  Result<double> v = json::get<double>(node);
  if (!v) return v.errors();
  if (!(v.value() > 0.0))
    return node.error("'" + node.label() + "' must be greater than 0, got " + node.value().dump());
  return v;
}

// {"scale": s} or {"scale": [sx, sy]}, optionally with "of": "name"; or {"width": w, "height": h}.
std::optional<SizeSpec> readSize(const Node& node, const std::string& resource, Collector& c,
                                 std::vector<NameRef>& refs) {
  if (!node.isObject()) {
    c.add(json::typeError(node,
                          "an object ({\"scale\": s}, {\"scale\": s, \"of\": name} or "
                          "{\"width\": w, \"height\": h})"));
    return std::nullopt;
  }
  if (!c.check(json::checkKeys(node, kSizeKeys, "size of resource '" + resource + "'")))
    return std::nullopt;
  const auto scale = node.find("scale"), of = node.find("of");
  const bool absolute = node.find("width") || node.find("height");
  SizeSpec size;
  if (absolute) {
    if (scale || of) {
      c.add(node.error("size of resource '" + resource +
                       "' mixes 'scale'/'of' with 'width'/'height'; use one or the other"));
      return std::nullopt;
    }
    const std::string what = "size of resource '" + resource + "'";
    const auto w = c.take(json::require(node, "width", what));
    const auto h = c.take(json::require(node, "height", what));
    if (!w || !h) return std::nullopt;
    const auto width = c.take(json::getInt(*w, 1, kMaxTextureSide));
    const auto height = c.take(json::getInt(*h, 1, kMaxTextureSide));
    if (!width || !height) return std::nullopt;
    size.mode = SizeSpec::Mode::absolute;
    size.width = *width;
    size.height = *height;
    return size;
  }
  if (!scale && !of) {
    c.add(node.error("size of resource '" + resource +
                     "' needs 'scale' (with an optional 'of') or 'width' and 'height'"));
    return std::nullopt;
  }
  size.mode = of ? SizeSpec::Mode::relative : SizeSpec::Mode::viewport;
  if (scale && scale->isArray()) {
    if (scale->size() != 2) {
      c.add(scale->error("expected [sx, sy] for 'scale', got an array of " +
                         std::to_string(scale->size()) + " values"));
      return std::nullopt;
    }
    const auto sx = c.take(positiveScale(scale->at(0)));
    const auto sy = c.take(positiveScale(scale->at(1)));
    if (!sx || !sy) return std::nullopt;
    size.scaleX = *sx;
    size.scaleY = *sy;
  } else if (scale) {
    if (!scale->value().is_number()) {
      c.add(json::typeError(*scale, "a number or [sx, sy]"));
      return std::nullopt;
    }
    const auto s = c.take(positiveScale(*scale));
    if (!s) return std::nullopt;
    size.scaleX = size.scaleY = *s;
  }
  if (of) {
    const auto name = c.take(json::get<std::string>(*of));
    if (!name) return std::nullopt;
    size.relativeTo = *name;
    refs.push_back({*name, *of, "size of resource '" + resource + "' is relative to"});
  }
  return size;
}

}  // namespace

std::optional<ResourceDesc> readResource(const Node& member, Collector& c,
                                         std::vector<NameRef>& refs) {
  ResourceDesc r;
  r.name = member.key();
  r.loc = member.keyLoc();
  if (r.name.empty()) {
    c.add(member.keyError("resource name must not be empty"));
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
    if (auto index = c.take(json::getChoice(*format, formatNames(), "format")))
      r.format = Format(*index);
  }
  if (auto size = member.find("size")) {
    if (auto spec = readSize(*size, r.name, c, refs)) r.size = *spec;
  }
  if (auto history = c.take(json::getOr(member, "history", false))) r.history = *history;
  if (c.errors().size() != before) return std::nullopt;
  return r;
}

}  // namespace fx::graph::detail
