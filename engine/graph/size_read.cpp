// The size reader (size_read.h). Each shape is checked in turn and the first problem of a shape
// ends the read, so a size with a wrong shape gives one error rather than a cascade.
#include "engine/graph/size_read.h"

#include <optional>
#include <string_view>
#include <vector>

#include "engine/core/error_ids.h"
#include "engine/graph/plan.h"

namespace fx::graph {
namespace {

using json::Collector;
using json::Node;

const std::vector<std::string_view> kSizeKeys = {"scale", "of", "width", "height"};

Result<double> positiveScale(const Node& node) {
  Result<double> v = json::get<double>(node);
  if (!v) return v.errors();
  if (!(v.value() > 0.0))
    return node.error(ErrorId::size_scale_not_positive,
                      "'" + node.label() + "' must be greater than 0, got " + node.value().dump());
  return v;
}

// {"width": w, "height": h}, each 1 to kMaxTextureSide.
Result<SizeSpec> readAbsolute(const Node& node, const std::string& what) {
  Collector c;
  if (node.find("scale") || node.find("of"))
    return node.error(ErrorId::size_mixed,
                      what + " mixes 'scale'/'of' with 'width'/'height'; use one or the other");
  const auto w = c.take(json::require(node, "width", what));
  const auto h = c.take(json::require(node, "height", what));
  if (!w || !h) return c.release();
  const auto width = c.take(json::getInt(*w, 1, kMaxTextureSide));
  const auto height = c.take(json::getInt(*h, 1, kMaxTextureSide));
  if (!width || !height) return c.release();
  return SizeSpec{SizeSpec::Mode::absolute, 1.0, 1.0, *width, *height};
}

// "scale": s or [sx, sy], each greater than 0. Sets both factors of `size`.
Status readScale(const Node& scale, SizeSpec& size) {
  Collector c;
  if (scale.isArray()) {
    if (scale.size() != 2)
      return scale.error(ErrorId::size_scale_arity,
                         "expected [sx, sy] for 'scale', got an array of " +
                             std::to_string(scale.size()) + " values");
    const auto sx = c.take(positiveScale(scale.at(0)));
    const auto sy = c.take(positiveScale(scale.at(1)));
    if (!sx || !sy) return c.release();
    size.scaleX = *sx;
    size.scaleY = *sy;
    return Ok{};
  }
  if (!scale.value().is_number()) return json::typeError(scale, "a number or [sx, sy]");
  const auto s = c.take(positiveScale(scale));
  if (!s) return c.release();
  size.scaleX = size.scaleY = *s;
  return Ok{};
}

}  // namespace

Result<SizeSpec> readSize(const Node& node, const std::string& what) {
  if (!node.isObject())
    return json::typeError(node,
                           "an object ({\"scale\": s}, {\"scale\": s, \"of\": name} or "
                           "{\"width\": w, \"height\": h})");
  if (Status keys = json::checkKeys(node, kSizeKeys, what); !keys) return keys.errors();
  if (node.find("width") || node.find("height")) return readAbsolute(node, what);
  const auto scale = node.find("scale"), of = node.find("of");
  if (!scale && !of)
    return node.error(ErrorId::size_missing,
                      what + " needs 'scale' (with an optional 'of') or 'width' and 'height'");
  SizeSpec size;
  size.mode = of ? SizeSpec::Mode::relative : SizeSpec::Mode::viewport;
  if (scale)
    if (Status s = readScale(*scale, size); !s) return s.errors();
  if (of) {
    Result<std::string> name = json::get<std::string>(*of);
    if (!name) return name.errors();
    size.relativeTo = name.value();
    size.relativeLoc = of->loc();
  }
  return size;
}

}  // namespace fx::graph
