// Errors as values. Every module returns these instead of throwing across its boundary, so the
// CLI, the tests and the viewer can all print `file:line:col: error: message` and carry on.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace fx {

// Which kind of error this is: an id from the catalogue in engine/core/error_ids.h, which lists
// the enumerators (docs/errors.md). It is declared here without them so that a new id rebuilds
// only the files that name ids. ErrorId{} is ErrorId::generic, the id of an error raised
// without one.
enum class ErrorId : uint16_t;

// A position in a user's file. line and col are 1-based; 0 means "unknown".
struct SourceLoc {
  std::string file;
  int line = 0;
  int col = 0;
};

struct Error {
  SourceLoc loc;
  std::string message;  // for people; its wording may change, the id does not
  ErrorId id{};         // for tests and tools

  // "file:line:col: error: message", dropping the parts of the location that are unknown.
  [[nodiscard]] std::string str() const;
};

[[nodiscard]] Error makeError(SourceLoc loc, std::string message);
[[nodiscard]] Error makeError(ErrorId id, SourceLoc loc, std::string message);

// Several errors at once, for commands that report every problem (validate, graph checks).
using Errors = std::vector<Error>;

[[nodiscard]] std::string formatErrors(const Errors& errors);

// Errors about the file `path` as a whole (it can't be opened, is not a regular file, is too
// large: no line) are moved to `namedAt`, the place in a user's file that names it, with the path
// leading the message; errors at a line of the file itself keep their location.
[[nodiscard]] Errors atNamingSite(Errors errors, const std::string& path, const SourceLoc& namedAt);

// Either a value or the errors that prevented it. Small on purpose: ok(), value(), errors().
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}
  Result(Error error) : data_(Errors{std::move(error)}) {}
  Result(Errors errors) : data_(std::move(errors)) {}

  [[nodiscard]] bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(data_); }
  const T& value() const& { return std::get<0>(data_); }
  T&& value() && { return std::get<0>(std::move(data_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Errors& errors() const { return std::get<1>(data_); }
  // The first error; convenient where only one can occur.
  const Error& error() const { return std::get<1>(data_).front(); }

 private:
  std::variant<T, Errors> data_;
};

// The formatted errors of a failed result, or "" for a good one. Safe to call either way, e.g.
// in test messages that are evaluated even when the check passes.
template <class T>
[[nodiscard]] std::string errorText(const Result<T>& r) {
  return r.ok() ? std::string() : formatErrors(r.errors());
}

// Result<void> equivalent.
struct Ok {};
using Status = Result<Ok>;

}  // namespace fx
