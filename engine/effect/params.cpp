#include "engine/effect/params.h"
#include "engine/core/error_text.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/core/error_ids.h"
#include "engine/core/file_read.h"
#include "engine/core/json_read.h"
#include "engine/core/names.h"

namespace fx::effect {
namespace {

const std::vector<std::string_view> kTypeNames = {"float", "int",  "bool",   "enum",   "vec2",
                                                  "vec3",  "vec4", "color3", "color4", "file"};

const std::vector<std::string_view> kParamKeys = {
    "type", "default", "min", "max", "step", "label", "description", "choices", "quality"};

// The test chain_expand.cpp makes to bind a texture as a 3D LUT.
bool isCubePath(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".cube") == 0;
}

bool isVector(ParamType t) { return paramComponents(t) > 1; }
bool isNumeric(ParamType t) {
  return t == ParamType::float_ || t == ParamType::int_ || isVector(t);
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

// json::typeError's message, with the length of an array that has the wrong one: "expected an
// array of 3 numbers for 'default', got an array of 2".
Error arrayError(const json::Node& node, const std::string& expected) {
  Error e = json::typeError(node, expected);
  const size_t at = e.message.find(", got an array");
  if (node.isArray() && at != std::string::npos)
    e.message.insert(at + 14, " of " + std::to_string(node.size()));
  return e;
}

// The numbers of an array of `n` into out.v (the caller checked the size).
Result<ParamValue> readComponents(const json::Node& node, int n, ParamValue out) {
  for (int k = 0; k < n; ++k) {
    auto x = json::get<double>(node.at(size_t(k)));
    if (!x) return x.errors();
    out.v[k] = x.value();
  }
  return out;
}

// A bound: a number (every component) or an array of as many numbers as the type has.
Result<ParamValue> parseBound(const json::Node& node, ParamType type) {
  ParamValue out;
  const int n = paramComponents(type);
  if (node.value().is_number()) {
    for (int k = 0; k < n; ++k) out.v[k] = node.value().get<double>();
    return out;
  }
  if (n > 1 && node.isArray() && int(node.size()) == n) return readComponents(node, n, out);
  return arrayError(node, n > 1 ? "a number or an array of " + std::to_string(n) + " numbers"
                                : std::string("a number"));
}

}  // namespace

std::string_view paramTypeName(ParamType t) { return kTypeNames[size_t(t)]; }

int paramComponents(ParamType t) {
  switch (t) {
    case ParamType::vec2: return 2;
    case ParamType::vec3:
    case ParamType::color3: return 3;
    case ParamType::vec4:
    case ParamType::color4: return 4;
    default: return 1;
  }
}

Result<ParamValue> parseParamValue(const json::Node& node, const ParamDesc& desc,
                                   const std::string& baseDir) {
  ParamValue out;
  auto scalar = [&out](auto v) -> Result<ParamValue> {
    if (!v) return v.errors();
    out.v[0] = double(v.value());
    return out;
  };
  switch (desc.type) {
    case ParamType::float_: return scalar(json::get<double>(node));
    case ParamType::int_: return scalar(json::get<int>(node));
    case ParamType::bool_: return scalar(json::get<bool>(node));
    case ParamType::enum_: {
      auto v = json::get<std::string>(node);
      if (!v) return v.errors();
      for (size_t k = 0; k < desc.choices.size(); ++k)
        if (desc.choices[k] == v.value()) return out.v[0] = double(k), out;
      // Not getChoice(): its "unknown WHAT 'x'" cannot say which parameter the choice is for.
      std::vector<std::string_view> choices(desc.choices.begin(), desc.choices.end());
      const std::string hint = didYouMean(v.value(), choices);
      return node.error(ErrorId::json_unknown_choice,
                        "unknown choice '" + v.value() + "' for '" + desc.name + "'" +
                            (hint.empty() ? "; expected one of " + quotedList(choices) : hint));
    }
    case ParamType::file: {
      auto v = json::get<std::string>(node);
      if (!v) return v.errors();
      if (v.value().empty())
        return node.error(ErrorId::param_empty_path, "empty path for '" + desc.name + "'");
      out.path = (std::filesystem::path(baseDir) / v.value()).lexically_normal().generic_string();
      if (Status s = checkPathLimits(out.path); !s)
        return node.error(s.error().id, s.error().message);
      // A file parameter whose default is a .cube LUT feeds a 3D texture: any other file would
      // reach the shader as a 2D image and fail there, far from the chain's line.
      if (isCubePath(desc.defaultValue.path) && !isCubePath(out.path))
        return node.error(
            ErrorId::lut_not_cube,
            "'" + desc.name + "' must be a .cube LUT file, got " + quoteValue(v.value()));
      return out;
    }
    default: {
      const int n = paramComponents(desc.type);
      if (!node.isArray() || int(node.size()) != n)
        return arrayError(node, "an array of " + std::to_string(n) + " numbers");
      return readComponents(node, n, out);
    }
  }
}

Result<ParamDesc> parseParamDesc(const json::Node& node, const std::string& baseDir) {
  json::Collector c;
  ParamDesc d;
  d.name = node.key();
  d.loc = node.keyLoc();
  if (!c.check(json::expectObject(node))) return c.release();
  c.check(json::checkKeys(node, kParamKeys, "parameter '" + d.name + "'"));
  auto typeNode = c.take(json::require(node, "type", "parameter '" + d.name + "'"));
  if (!typeNode) return c.release();
  auto type = c.take(json::getChoice(*typeNode, kTypeNames, "parameter type"));
  if (!type) return c.release();
  d.type = ParamType(*type);
  d.label = c.take(json::getOr<std::string>(node, "label", d.name)).value_or(d.name);
  d.description = c.take(json::getOr<std::string>(node, "description", "")).value_or("");
  d.step = c.take(json::getOr<double>(node, "step", 0.0)).value_or(0.0);
  d.quality = c.take(json::getOr<bool>(node, "quality", false)).value_or(false);

  if (auto choices = node.find("choices")) {
    if (d.type != ParamType::enum_) {
      c.add(
          choices->keyError(ErrorId::param_enum_choices, "'choices' is only for enum parameters"));
    } else if (auto list = c.take(json::get<std::vector<std::string>>(*choices))) {
      d.choices = *list;
      if (d.choices.empty())
        c.add(choices->error(ErrorId::param_enum_choices, "an enum needs at least one choice"));
    }
  } else if (d.type == ParamType::enum_) {
    c.add(node.error(ErrorId::json_missing_key,
                     "enum parameter '" + d.name + "' is missing required key 'choices'"));
  }
  for (const char* key : {"min", "max"}) {
    auto bound = node.find(key);
    if (!bound) continue;
    if (!isNumeric(d.type)) {
      c.add(bound->keyError(ErrorId::param_bound_not_numeric,
                            std::string("'") + key + "' is only for numeric parameters"));
      continue;
    }
    if (auto v = c.take(parseBound(*bound, d.type))) {
      (key[1] == 'i' ? d.min : d.max) = *v;
      (key[1] == 'i' ? d.hasMin : d.hasMax) = true;
    }
  }
  if (d.hasMin && d.hasMax)
    for (int k = 0; k < paramComponents(d.type); ++k)
      if (d.min.v[k] > d.max.v[k])
        c.add(
            node.error(ErrorId::param_min_above_max, "'min' is above 'max' for '" + d.name + "'"));
  if (!c.ok()) return c.release();

  auto def = c.take(json::require(node, "default", "parameter '" + d.name + "'"));
  if (!def) return c.release();
  auto value = c.take(parseParamValue(*def, d, baseDir));
  if (!value) return c.release();
  d.defaultValue = *value;
  ParamValue clamped = d.defaultValue;
  if (std::string change = clampParam(clamped, d); !change.empty()) {
    // An error, so nothing is clamped: drop the "; clamped to X" that warnings carry.
    change = change.substr(0, change.find("; clamped"));
    c.add(def->error(ErrorId::param_default_out_of_range,
                     "default of '" + d.name + "' is out of range: " + change));
  }
  if (!c.ok()) return c.release();
  return d;
}

std::string clampParam(ParamValue& value, const ParamDesc& desc) {
  if (!isNumeric(desc.type)) return "";
  std::string change;
  for (int k = 0; k < paramComponents(desc.type); ++k) {
    double& x = value.v[k];
    // Rounding an int is expected (a slider's 2.6 is 3), not a change worth a warning.
    if (desc.type == ParamType::int_) x = std::round(x);
    const double before = x;
    if (std::isnan(x)) {  // a viewer's typed "nan": the nearest bound there is, if any
      if (desc.hasMin)
        x = desc.min.v[k];
      else if (desc.hasMax)
        x = desc.max.v[k];
      if (!std::isnan(x) && change.empty()) change = "nan is not a number; set to " + number(x);
      continue;
    }
    if (desc.hasMin && x < desc.min.v[k]) x = desc.min.v[k];
    if (desc.hasMax && x > desc.max.v[k]) x = desc.max.v[k];
    if (x != before && change.empty()) {
      const bool above = before > x;
      change = number(before) + " is " + (above ? "above the maximum " : "below the minimum ") +
               number(x) + "; clamped to " + number(x);
    }
  }
  return change;
}

}  // namespace fx::effect
