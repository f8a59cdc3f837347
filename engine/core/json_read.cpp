#include "engine/core/json_read.h"
#include "engine/core/error_text.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "engine/core/error_ids.h"
#include "engine/core/names.h"

namespace fx::json {
namespace {

// A short echo of a scalar, so "got a number (3)" says which value was meant.
std::string preview(const Value& value) {
  if (value.is_number() || value.is_boolean()) return " (" + value.dump() + ")";
  if (value.is_string()) {
    std::string s = value.dump();
    if (s.size() > 32) s = s.substr(0, 28) + "...\"";
    return " (" + s + ")";
  }
  return "";
}

std::string inQuotes(std::string_view s) { return quoteValue(s); }

Result<int64_t> getInteger(const Node& node) {
  const Value& v = node.value();
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max()))
      return typeError(node, "an integer that fits in 64 bits");
    return v.get<int64_t>();
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::floor(d) == d && std::abs(d) < 9.0e15) return int64_t(d);
  }
  return typeError(node, "an integer");
}

}  // namespace

std::string typeName(const Value& value) {
  switch (value.type()) {
    case Value::value_t::object: return "an object";
    case Value::value_t::array: return "an array";
    case Value::value_t::string: return "a string";
    case Value::value_t::boolean: return "a boolean";
    case Value::value_t::number_integer:
    case Value::value_t::number_unsigned:
    case Value::value_t::number_float: return "a number";
    case Value::value_t::null: return "null";
    default: return "an invalid value";
  }
}

Error typeError(const Node& node, std::string_view expected) {
  std::string message = "expected " + std::string(expected);
  if (!node.label().empty()) message += " for " + inQuotes(node.label());
  message += ", got " + typeName(node.value()) + preview(node.value());
  return node.error(ErrorId::json_type, std::move(message));
}

Status expectObject(const Node& node) {
  if (!node.isObject()) return typeError(node, "an object");
  return Ok{};
}

Status expectArray(const Node& node) {
  if (!node.isArray()) return typeError(node, "an array");
  return Ok{};
}

template <>
Result<std::string> get<std::string>(const Node& node) {
  if (!node.isString()) return typeError(node, "a string");
  return node.value().get<std::string>();
}

template <>
Result<bool> get<bool>(const Node& node) {
  if (!node.value().is_boolean()) return typeError(node, "a boolean");
  return node.value().get<bool>();
}

template <>
Result<double> get<double>(const Node& node) {
  if (!node.value().is_number()) return typeError(node, "a number");
  return node.value().get<double>();
}

template <>
Result<int64_t> get<int64_t>(const Node& node) {
  return getInteger(node);
}

template <>
Result<int> get<int>(const Node& node) {
  Result<int64_t> v = getInteger(node);
  if (!v) return v.errors();
  if (v.value() < std::numeric_limits<int>::min() || v.value() > std::numeric_limits<int>::max())
    return typeError(node, "an integer that fits in 32 bits");
  return int(v.value());
}

template <>
Result<std::vector<std::string>> get<std::vector<std::string>>(const Node& node) {
  if (!node.isArray()) return typeError(node, "an array of strings");
  Collector c;
  std::vector<std::string> out;
  for (const Node& element : node.children())
    if (auto s = c.take(get<std::string>(element))) out.push_back(std::move(*s));
  if (!c.ok()) return c.release();
  return out;
}

Result<int> getInt(const Node& node, int lo, int hi) {
  Result<int64_t> v = getInteger(node);
  if (!v) return v.errors();
  if (v.value() < lo || v.value() > hi) {
    const std::string name = node.label().empty() ? "value" : inQuotes(node.label());
    return node.error(ErrorId::json_out_of_range, name + " must be between " + std::to_string(lo) +
                                                      " and " + std::to_string(hi) + ", got " +
                                                      std::to_string(v.value()));
  }
  return int(v.value());
}

Result<int> getChoice(const Node& node, const std::vector<std::string_view>& choices,
                      std::string_view what) {
  Result<std::string> s = get<std::string>(node);
  if (!s) return s.errors();
  for (size_t i = 0; i < choices.size(); ++i)
    if (choices[i] == s.value()) return int(i);
  std::string message = "unknown " + std::string(what) + " " + inQuotes(s.value());
  const std::string hint = didYouMean(s.value(), choices);
  message += hint.empty() ? "; expected one of " + quotedList(choices) : hint;
  return node.error(ErrorId::json_unknown_choice, std::move(message));
}

Status checkKeys(const Node& object, const std::vector<std::string_view>& allowed,
                 std::string_view what) {
  Collector c;
  for (const Node& member : object.children()) {
    if (!object.isObject()) break;
    if (std::find(allowed.begin(), allowed.end(), member.key()) != allowed.end()) continue;
    std::string message = "unknown key " + inQuotes(member.key());
    if (!what.empty()) message += " in " + std::string(what);
    const std::string hint = didYouMean(member.key(), allowed);
    message += hint.empty() ? "; expected one of " + quotedList(allowed) : hint;
    c.add(member.keyError(ErrorId::json_unknown_key, std::move(message)));
  }
  if (!c.ok()) return c.release();
  return Ok{};
}

Result<Node> require(const Node& object, std::string_view key, std::string_view what) {
  if (auto member = object.find(key)) return *member;
  return object.error(ErrorId::json_missing_key,
                      std::string(what) + " is missing required key " + inQuotes(key));
}

bool Collector::check(const Status& status) {
  if (!status) add(status.errors());
  return status.ok();
}

Errors Collector::release() {
  // Files keep the order in which they first appear; within a file, errors go by position.
  std::vector<std::string> files;
  for (const Error& e : errors_)
    if (std::find(files.begin(), files.end(), e.loc.file) == files.end())
      files.push_back(e.loc.file);
  auto key = [&](const Error& e) {
    const auto file = std::find(files.begin(), files.end(), e.loc.file) - files.begin();
    return std::make_tuple(file, e.loc.line, e.loc.col);
  };
  std::stable_sort(errors_.begin(), errors_.end(),
                   [&](const Error& a, const Error& b) { return key(a) < key(b); });
  return std::move(errors_);
}

}  // namespace fx::json
