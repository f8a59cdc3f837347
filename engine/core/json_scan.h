// Source positions for JSON text: byte offsets to line:col, and the offset of every value and key
// by JSON pointer. nlohmann-json validates and builds the values; it keeps no positions, so this
// scanner walks the same (already valid) text again and records them.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/limits.h"

namespace fx::json {

// Maps byte offsets in a text to 1-based line and column. Columns count UTF-8 code points, so a
// caret under "é" lands where an editor puts it. Lines end at '\n' (CRLF files work unchanged:
// the '\r' is the line's last character). A leading UTF-8 byte order mark is not counted.
// A lookup costs O(log lines + kBlock), however long the line: one-line (minified) JSON with
// 100,000 values would be quadratic if each column were counted from its line's start.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text);
  [[nodiscard]] SourceLoc at(size_t offset, const std::string& file) const;

 private:
  static constexpr size_t kBlock = 64;
  // Code points in text[0, offset).
  [[nodiscard]] size_t codePointsBefore(size_t offset) const;

  std::string_view text_;
  std::vector<size_t> lineStarts_;
  std::vector<size_t> blockCodePoints_;  // code points before each kBlock-byte block
};

// The checks made on JSON text before it is parsed: at most limits::kJsonBytes long (else
// json_too_large), no NUL byte (json_nul_byte; nlohmann would end the document there and ignore
// the rest), and objects and arrays nested at most kMaxDepth + 1 deep (json_too_deep, at the
// bracket that goes too deep), so no parser or scanner ever recurses deeper than that.
[[nodiscard]] Status precheckText(std::string_view text, const std::string& file);

// Byte offsets of one value: where the value starts and, for an object member, where its key's
// opening quote is (equal to `value` for array elements and the root).
struct ValueOffsets {
  size_t value = 0;
  size_t key = 0;
};

using LocationMap = std::unordered_map<std::string, ValueOffsets>;

// RFC 6901 pointer building: "~" -> "~0", "/" -> "~1".
[[nodiscard]] std::string pointerAppend(const std::string& pointer, std::string_view key);
[[nodiscard]] std::string pointerAppend(const std::string& pointer, size_t index);

// Scans valid JSON `text` and fills `out` with the offsets of every value, keyed by JSON pointer
// ("" is the root). Reports each duplicate key in an object (nlohmann silently keeps the last)
// and nesting deeper than kMaxDepth, at their locations in `file`.
inline constexpr int kMaxDepth = limits::kJsonDepth;
[[nodiscard]] Status scanLocations(std::string_view text, const std::string& file,
                                   LocationMap* out);

// JSON whitespace, and the characters that end a bare token (a number or a literal).
[[nodiscard]] bool isSpace(char c);
[[nodiscard]] bool isDelimiter(char c);

// Offset of the first byte of the JSON token containing `offset`, found by lexing from the start.
// Used to point parse errors at the start of a bad token rather than where the lexer gave up.
[[nodiscard]] size_t tokenStart(std::string_view text, size_t offset);

}  // namespace fx::json
