// Errors as "file:line:col: id" lines: which errors a bad file gives and where, independent of
// their wording, so tests assert the catalogue's ids (engine/core/error_ids.h, docs/errors.md)
// and keep full-message checks for a few cases only.
#pragma once

#include <string>
#include <vector>

#include "engine/core/error_ids.h"
#include "tests/doctest_string_lists.h"

namespace fx::test {

// "file:line:col: id", dropping the parts of the location that are unknown as Error::str() does.
inline std::string idAt(const Error& e) {
  std::string out;
  if (!e.loc.file.empty()) {
    out += e.loc.file;
    if (e.loc.line > 0) {
      out += ":" + std::to_string(e.loc.line);
      if (e.loc.col > 0) out += ":" + std::to_string(e.loc.col);
    }
    out += ": ";
  }
  return out + std::string(errorIdName(e.id));
}

inline std::vector<std::string> errorIds(const Errors& errors) {
  std::vector<std::string> out;
  for (const Error& e : errors) out.push_back(idAt(e));
  return out;
}

// The lines of a failed result; empty for a good one.
template <class T>
std::vector<std::string> errorIds(const Result<T>& r) {
  return r.ok() ? std::vector<std::string>() : errorIds(r.errors());
}

}  // namespace fx::test
