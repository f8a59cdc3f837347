// Checked reading of JSON documents for loaders (graph, effect and chain files).
//
// Every failure is an Error at the offending value's file:line:col with a message that says what
// was expected and what was found:
//   "expected a string for 'name', got a number (3)"
//   "unknown key 'raeds' in pass 'blur'; did you mean 'reads'?"
//   "unknown kind 'fulscreen'; did you mean 'fullscreen'?"
//   "pass is missing required key 'name'"
// A Collector gathers the errors of many such reads so a loader can report every problem at once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"

namespace fx::json {

// With an article, for messages: "an object", "an array", "a string", "a number", "a boolean",
// "null".
[[nodiscard]] std::string typeName(const Value& value);

// "expected a string for 'name', got a number (3)" at the node (no "for ..." at the root).
[[nodiscard]] Error typeError(const Node& node, std::string_view expected);

[[nodiscard]] Status expectObject(const Node& node);
[[nodiscard]] Status expectArray(const Node& node);

// Typed value of a node. Supported: std::string, bool, double, int, int64_t (integral numbers;
// 2.0 is accepted, 2.5 is not) and std::vector<std::string> (every bad element is reported).
template <class T>
[[nodiscard]] Result<T> get(const Node& node);
template <>
Result<std::string> get<std::string>(const Node& node);
template <>
Result<bool> get<bool>(const Node& node);
template <>
Result<double> get<double>(const Node& node);
template <>
Result<int> get<int>(const Node& node);
template <>
Result<int64_t> get<int64_t>(const Node& node);
template <>
Result<std::vector<std::string>> get<std::vector<std::string>>(const Node& node);

// An integer in [lo, hi]: "'width' must be between 1 and 16384, got 0".
[[nodiscard]] Result<int> getInt(const Node& node, int lo, int hi);

// One of `choices`, returned as its index. `what` names the value in the message:
// "unknown kind 'fulscreen'; did you mean 'fullscreen'?" or, with no close match,
// "unknown kind 'x'; expected one of 'scene', 'mask', 'fullscreen', 'masked'".
[[nodiscard]] Result<int> getChoice(const Node& node, const std::vector<std::string_view>& choices,
                                    std::string_view what);

// Reports every key of `object` not in `allowed`, at the key, with the nearest allowed key as a
// suggestion. `what` names the object ("pass 'blur'", "graph"). Non-objects pass unchecked.
[[nodiscard]] Status checkKeys(const Node& object, const std::vector<std::string_view>& allowed,
                               std::string_view what);

// Member `key`, or "<what> is missing required key '<key>'" at the object.
[[nodiscard]] Result<Node> require(const Node& object, std::string_view key, std::string_view what);

// Typed member `key` of `object`; `fallback` when absent.
template <class T>
[[nodiscard]] Result<T> getOr(const Node& object, std::string_view key, T fallback) {
  if (auto member = object.find(key)) return get<T>(*member);
  return fallback;
}

// Typed member `key` of `object`; an error at the object when absent.
template <class T>
[[nodiscard]] Result<T> getRequired(const Node& object, std::string_view key,
                                    std::string_view what) {
  Result<Node> member = require(object, key, what);
  if (!member) return member.errors();
  return get<T>(member.value());
}

// Accumulates errors across many reads:
//   Collector c;
//   auto name = c.take(getRequired<std::string>(pass, "name", "pass"));
//   c.check(checkKeys(pass, kPassKeys, "pass"));
//   if (!c.ok()) return c.release();
class Collector {
 public:
  // The value of a good result; records the errors of a bad one and returns nullopt.
  template <class T>
  std::optional<T> take(Result<T> result) {
    if (result) return std::move(result).value();
    add(result.errors());
    return std::nullopt;
  }
  // Records the errors of a failed status; returns whether it succeeded.
  bool check(const Status& status);
  void add(Error error) { errors_.push_back(std::move(error)); }
  void add(const Errors& errors) { errors_.insert(errors_.end(), errors.begin(), errors.end()); }

  [[nodiscard]] bool ok() const { return errors_.empty(); }
  [[nodiscard]] const Errors& errors() const { return errors_; }
  // The errors, sorted by position in the file (stable, so equal positions keep their order).
  [[nodiscard]] Errors release();

 private:
  Errors errors_;
};

}  // namespace fx::json
