#include "engine/core/error.h"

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

std::string formatErrors(const Errors& errors) {
  std::string out;
  for (const Error& e : errors) out += e.str() + "\n";
  return out;
}

}  // namespace fx
