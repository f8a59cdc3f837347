// Source positions for JSON text: byte offsets to line:col, the checks made before parsing, and
// the lexing helpers that the document builder (json_build.cpp) and parse errors share.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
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

// The same line and column as LineIndex, for offsets visited in increasing order: each look-up
// counts from the previous one, so all of them together cost one pass over the text and no table.
// For a reader that needs each value's location as it meets it (engine/graph/graph_file_fast.cpp).
class LineCounter {
 public:
  explicit LineCounter(std::string_view text);
  // `offset` must be at least every offset asked before.
  [[nodiscard]] SourceLoc at(size_t offset, const std::string& file);

 private:
  std::string_view text_;
  size_t offset_;  // where line_ and col_ are
  int line_ = 1, col_ = 1;
};

// The checks made on JSON text before it is parsed: at most limits::kJsonBytes long (else
// json_too_large), no NUL byte (json_nul_byte; nlohmann would end the document there and ignore
// the rest), and objects and arrays nested at most kMaxDepth + 1 deep (json_too_deep, at the
// bracket that goes too deep), so no parser or scanner ever recurses deeper than that.
[[nodiscard]] Status precheckText(std::string_view text, const std::string& file);

// RFC 6901 pointer building: "~" -> "~0", "/" -> "~1".
[[nodiscard]] std::string pointerAppend(const std::string& pointer, std::string_view key);
[[nodiscard]] std::string pointerAppend(const std::string& pointer, size_t index);

// Values may nest this deep below the root (limits::kJsonDepth).
inline constexpr int kMaxDepth = limits::kJsonDepth;

// JSON whitespace, and the characters that end a bare token (a number or a literal).
[[nodiscard]] bool isSpace(char c);
[[nodiscard]] bool isDelimiter(char c);
// 3 when the text starts with a UTF-8 byte order mark (which JSON parsers skip), else 0.
[[nodiscard]] size_t skipBom(std::string_view text);
// Index just past the string token that starts at `p` (a '"'); the text's end if unterminated.
[[nodiscard]] size_t skipString(std::string_view text, size_t p);

// Follows the events of nlohmann's SAX parser through the text they come from, so that a handler
// knows where each value and key starts (the parser itself reports no positions). Every event
// follows a token the parser has already checked, so the cursor steps over that token without
// checking it again: first the separators before it (whitespace, ',' and ':'), then the token.
class TokenCursor {
 public:
  explicit TokenCursor(std::string_view text) : text_(text), pos_(skipBom(text)) {}

  // Steps over the separators and returns where the next token starts.
  size_t next() {
    while (pos_ < text_.size() &&
           (isSpace(text_[pos_]) || text_[pos_] == ',' || text_[pos_] == ':'))
      ++pos_;
    return pos_;
  }
  // Step over the token at the cursor (next() has been called): a string or key, a number or a
  // literal, or one bracket.
  void skipString() { pos_ = json::skipString(text_, pos_); }
  void skipScalar() {
    while (pos_ < text_.size() && !isDelimiter(text_[pos_])) ++pos_;
  }
  void skipBracket() { ++pos_; }
  // Steps over the separators and the closing bracket of an object or array.
  void close() {
    next();
    ++pos_;
  }

 private:
  std::string_view text_;
  size_t pos_;
};

// Offset of the first byte of the JSON token containing `offset`, found by lexing from the start.
// Used to point parse errors at the start of a bad token rather than where the lexer gave up.
[[nodiscard]] size_t tokenStart(std::string_view text, size_t offset);

}  // namespace fx::json
