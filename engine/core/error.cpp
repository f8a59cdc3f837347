#include "engine/core/error.h"

#include "engine/core/error_ids.h"

namespace fx {

std::string Error::str() const {
  std::string out;
  if (!loc.file.empty()) {
    out += loc.file;
    if (loc.line > 0) {
      out += ":" + std::to_string(loc.line);
      if (loc.col > 0) out += ":" + std::to_string(loc.col);
    }
    out += ": ";
  }
  out += "error: " + message;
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
  for (const Error& e : errors) out += e.str() + "\n";
  return out;
}

}  // namespace fx
