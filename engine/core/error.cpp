#include "engine/core/error.h"
#include "engine/core/error_text.h"

#include <algorithm>
#include <cstdio>

#include "engine/core/error_ids.h"
#include "engine/core/limits.h"

namespace fx {
namespace {

// `keepBreaks`: a '\n' stays a line break, followed by an indent unless the next line already
// starts with white space.
std::string escape(std::string_view text, bool keepBreaks) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n' && keepBreaks) {
      out += '\n';
      if (i + 1 < text.size() && text[i + 1] != ' ' && text[i + 1] != '\t') out += "  ";
    } else if (c == '\t' && keepBreaks) {
      out += '\t';
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == 0) {
      out += "\\0";
    } else if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", unsigned(c));
      out += hex;
    } else {
      out += char(c);
    }
  }
  return out;
}

}  // namespace

std::string escapeControls(std::string_view text) { return escape(text, false); }
std::string quoteValue(std::string_view value) { return "'" + escape(value, false) + "'"; }

std::string Error::str() const {
  std::string out;
  if (!loc.file.empty()) {
    out += escape(loc.file, false);
    if (loc.line > 0) {
      out += ":" + std::to_string(loc.line);
      if (loc.col > 0) out += ":" + std::to_string(loc.col);
    }
    out += ": ";
  }
  out += "error: " + escape(message, true);
  return out;
}

Error makeError(SourceLoc loc, std::string message) {
  return Error{std::move(loc), std::move(message)};
}

Error makeError(ErrorId id, SourceLoc loc, std::string message) {
  return Error{std::move(loc), std::move(message), id};
}

namespace {

struct ErrorIdInfo {
  std::string_view name, summary;
};

constexpr ErrorIdInfo kErrorIds[] = {
#define FX_ERROR_ID_INFO(name, summary) {#name, summary},
    FX_ERROR_IDS(FX_ERROR_ID_INFO)
#undef FX_ERROR_ID_INFO
};
static_assert(sizeof(kErrorIds) / sizeof(kErrorIds[0]) == size_t(kErrorIdCount));

}  // namespace

std::string_view errorIdName(ErrorId id) {
  return size_t(id) < size_t(kErrorIdCount) ? kErrorIds[size_t(id)].name : std::string_view();
}

std::string_view errorIdSummary(ErrorId id) {
  return size_t(id) < size_t(kErrorIdCount) ? kErrorIds[size_t(id)].summary : std::string_view();
}

std::string formatErrors(const Errors& errors) {
  std::string out;
  const size_t shown = std::min(errors.size(), limits::kErrorsShown);
  for (size_t i = 0; i < shown; ++i) out += errors[i].str() + "\n";
  if (errors.size() > shown)
    out += "note: " + std::to_string(errors.size() - shown) + " more error" +
           (errors.size() - shown == 1 ? "" : "s") + " left out (the first " +
           std::to_string(shown) + " are shown)\n";
  return out;
}

Errors atNamingSite(Errors errors, const std::string& path, const SourceLoc& namedAt) {
  if (namedAt.file.empty()) return errors;
  for (Error& e : errors) {
    if (e.loc.file != path || e.loc.line != 0) continue;
    e.message = quoteValue(path) + ": " + e.message;
    e.loc = namedAt;
  }
  return errors;
}

}  // namespace fx
