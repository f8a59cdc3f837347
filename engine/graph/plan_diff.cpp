#include "engine/graph/plan_diff.h"

#include <map>
#include <optional>

#include "engine/core/names.h"

namespace fx::graph {
namespace {

using json::Value;

std::string show(const Value& v) {
  std::string s = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (s.size() > 160) s = s.substr(0, 156) + " ...";
  return s;
}

std::string member(const std::string& path, const std::string& key) {
  if (path.empty()) return key;
  return path + (path.back() == '"' ? ": " : ".") + key;  // after a named element, read as a label
}

std::string line(const std::string& path, const std::string& message) {
  return (path.empty() ? std::string("plan") : path) + ": " + message;
}

// Element names when every element is an object with a unique string "name".
std::optional<std::vector<std::string>> elementNames(const Value& array) {
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (const Value& e : array) {
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string()) return std::nullopt;
    names.push_back(e["name"].get<std::string>());
    if (seen[names.back()]++) return std::nullopt;
  }
  return names;
}

int indexOf(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return int(i);
  return -1;
}

void diff(const std::string& path, const Value& e, const Value& a, std::vector<std::string>& out);

void diffNamed(const std::string& path, const Value& e, const Value& a,
               const std::vector<std::string>& en, const std::vector<std::string>& an,
               std::vector<std::string>& out) {
  std::vector<std::string> commonE, commonA;  // shared names, in each side's order
  for (size_t i = 0; i < en.size(); ++i) {
    if (indexOf(an, en[i]) < 0)
      out.push_back(
          line(path, "missing \"" + en[i] + "\" (expected at [" + std::to_string(i) + "])"));
    else
      commonE.push_back(en[i]);
  }
  for (size_t i = 0; i < an.size(); ++i) {
    if (indexOf(en, an[i]) < 0)
      out.push_back(line(path, "unexpected \"" + an[i] + "\" at [" + std::to_string(i) + "]"));
    else
      commonA.push_back(an[i]);
  }
  if (commonE != commonA)
    out.push_back(line(
        path, "order differs: expected " + joinNames(commonE) + "; got " + joinNames(commonA)));
  for (size_t i = 0; i < an.size(); ++i) {
    const int j = indexOf(en, an[i]);
    if (j < 0) continue;
    diff(path + "[" + std::to_string(i) + "] \"" + an[i] + "\"", e[size_t(j)], a[i], out);
  }
}

void diffArrays(const std::string& path, const Value& e, const Value& a,
                std::vector<std::string>& out) {
  const auto en = elementNames(e), an = elementNames(a);
  if (en && an && !(e.empty() && a.empty())) return diffNamed(path, e, a, *en, *an, out);
  bool structured = false;
  for (const Value* side : {&e, &a})
    for (const Value& v : *side) structured = structured || v.is_structured();
  if (!structured) {
    if (e != a) out.push_back(line(path, "expected " + show(e) + ", got " + show(a)));
    return;
  }
  const size_t common = std::min(e.size(), a.size());
  for (size_t i = 0; i < common; ++i) diff(path + "[" + std::to_string(i) + "]", e[i], a[i], out);
  if (e.size() != a.size())
    out.push_back(line(path, "expected " + std::to_string(e.size()) + " elements, got " +
                                 std::to_string(a.size())));
}

void diff(const std::string& path, const Value& e, const Value& a, std::vector<std::string>& out) {
  if (e.is_object() && a.is_object()) {
    for (auto it = e.begin(); it != e.end(); ++it) {
      if (!a.contains(it.key()))
        out.push_back(
            line(path, "missing key \"" + it.key() + "\" (expected " + show(it.value()) + ")"));
      else
        diff(member(path, it.key()), it.value(), a[it.key()], out);
    }
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!e.contains(it.key()))
        out.push_back(
            line(path, "unexpected key \"" + it.key() + "\" (got " + show(it.value()) + ")"));
    return;
  }
  if (e.is_array() && a.is_array()) return diffArrays(path, e, a, out);
  if (e != a) out.push_back(line(path, "expected " + show(e) + ", got " + show(a)));
}

}  // namespace

std::vector<std::string> diffPlanJson(const Value& expected, const Value& actual) {
  std::vector<std::string> out;
  diff("", expected, actual, out);
  return out;
}

}  // namespace fx::graph
