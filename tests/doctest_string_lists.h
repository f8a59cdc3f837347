// Lists of names and messages print one per line when a CHECK on them fails; errorStrings()
// turns a result's errors into such a list.
#pragma once

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "engine/core/error.h"

namespace doctest {
template <>
struct StringMaker<std::vector<std::string>> {
  static String convert(const std::vector<std::string>& v) {
    std::string out = "{";
    for (const std::string& s : v) out += "\n  \"" + s + "\"";
    out += v.empty() ? "}" : "\n}";
    return String(out.c_str());
  }
};
}  // namespace doctest

namespace fx::test {

// Names or messages, printed one per line when a CHECK on them fails.
using Lines = std::vector<std::string>;

// "file:line:col: error: message" of each error; empty for a good result.
template <class T>
std::vector<std::string> errorStrings(const Result<T>& r) {
  std::vector<std::string> out;
  if (!r.ok())
    for (const Error& e : r.errors()) out.push_back(e.str());
  return out;
}

}  // namespace fx::test
