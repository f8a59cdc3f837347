#include "engine/core/json_scan.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "engine/core/error_ids.h"

namespace fx::json {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

size_t skipBom(std::string_view text) { return text.substr(0, 3) == kBom ? 3 : 0; }

// Index just past the string token starting at `p` (a '"'); the text's end if unterminated.
size_t skipString(std::string_view text, size_t p) {
  ++p;
  while (p < text.size() && text[p] != '"') p += text[p] == '\\' ? 2 : 1;
  return std::min(p + 1, text.size());
}

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& file, LocationMap* out)
      : text_(text), file_(file), lines_(text), out_(out) {}

  Errors run() {
    pos_ = skipBom(text_);
    value("", std::string::npos, 0);
    return std::move(errors_);
  }

 private:
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  }

  // `keyOffset` is npos for array elements and the root.
  void value(const std::string& pointer, size_t keyOffset, int depth) {
    skipSpace();
    if (stopped_ || pos_ >= text_.size()) return;
    const size_t start = pos_;
    (*out_)[pointer] = {start, keyOffset == std::string::npos ? start : keyOffset};
    if (depth > kMaxDepth) {
      errors_.push_back(
          makeError(ErrorId::json_too_deep, lines_.at(start, file_),
                    "JSON nesting is deeper than " + std::to_string(kMaxDepth) + " levels"));
      stopped_ = true;
      return;
    }
    const char c = text_[pos_];
    if (c == '{') {
      object(pointer, depth);
    } else if (c == '[') {
      array(pointer, depth);
    } else if (c == '"') {
      pos_ = skipString(text_, pos_);
    } else {
      while (pos_ < text_.size() && !isDelimiter(text_[pos_])) ++pos_;
    }
  }

  void object(const std::string& pointer, int depth) {
    ++pos_;                              // '{'
    std::map<std::string, size_t> seen;  // key -> offset of its first occurrence
    while (!stopped_) {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] == '}') break;
      const size_t keyStart = pos_;
      pos_ = skipString(text_, pos_);
      const std::string key = decodeKey(text_.substr(keyStart, pos_ - keyStart));
      const auto [it, fresh] = seen.emplace(key, keyStart);
      if (!fresh) {
        const SourceLoc first = lines_.at(it->second, file_);
        errors_.push_back(makeError(ErrorId::json_duplicate_key, lines_.at(keyStart, file_),
                                    "duplicate key '" + key + "' (first defined at line " +
                                        std::to_string(first.line) + ", column " +
                                        std::to_string(first.col) + ")"));
      }
      skipSpace();
      ++pos_;  // ':'
      value(pointerAppend(pointer, key), keyStart, depth + 1);
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == ',') ++pos_;
    }
    ++pos_;  // '}'
  }

  void array(const std::string& pointer, int depth) {
    ++pos_;  // '['
    for (size_t index = 0; !stopped_; ++index) {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] == ']') break;
      value(pointerAppend(pointer, index), std::string::npos, depth + 1);
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == ',') ++pos_;
    }
    ++pos_;  // ']'
  }

  // Keys with escapes ("\u00e9", "\/") decode exactly as nlohmann decodes them.
  static std::string decodeKey(std::string_view quoted) {
    if (quoted.find('\\') == std::string_view::npos)
      return std::string(quoted.substr(1, quoted.size() >= 2 ? quoted.size() - 2 : 0));
    try {
      return nlohmann::json::parse(quoted).get<std::string>();
    } catch (const nlohmann::json::exception&) {
      return std::string(quoted);  // unreachable for validated text
    }
  }

  std::string_view text_;
  const std::string& file_;
  LineIndex lines_;
  LocationMap* out_;
  Errors errors_;
  size_t pos_ = 0;
  bool stopped_ = false;
};

}  // namespace

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isDelimiter(char c) {
  return isSpace(c) || c == ',' || c == ':' || c == '[' || c == ']' || c == '{' || c == '}' ||
         c == '"';
}

namespace {

bool startsCodePoint(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }

}  // namespace

LineIndex::LineIndex(std::string_view text) : text_(text) {
  lineStarts_.push_back(0);
  blockCodePoints_.reserve(text.size() / kBlock + 1);
  size_t codePoints = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (i % kBlock == 0) blockCodePoints_.push_back(codePoints);
    if (text[i] == '\n') lineStarts_.push_back(i + 1);
    if (startsCodePoint(text[i])) ++codePoints;
  }
  if (text.size() % kBlock == 0) blockCodePoints_.push_back(codePoints);  // for offset == size
}

size_t LineIndex::codePointsBefore(size_t offset) const {
  const size_t block = offset / kBlock;
  size_t n = blockCodePoints_[block];
  for (size_t i = block * kBlock; i < offset; ++i) n += startsCodePoint(text_[i]) ? 1 : 0;
  return n;
}

SourceLoc LineIndex::at(size_t offset, const std::string& file) const {
  offset = std::min(offset, text_.size());
  const auto next = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  const size_t line = size_t(next - lineStarts_.begin());
  size_t start = lineStarts_[line - 1];
  if (line == 1) start = std::min(offset, skipBom(text_));
  const size_t col = 1 + codePointsBefore(offset) - codePointsBefore(start);
  return SourceLoc{file, int(line), int(col)};
}

std::string pointerAppend(const std::string& pointer, std::string_view key) {
  std::string out = pointer + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string pointerAppend(const std::string& pointer, size_t index) {
  return pointer + "/" + std::to_string(index);
}

Status scanLocations(std::string_view text, const std::string& file, LocationMap* out) {
  Errors errors = Scanner(text, file, out).run();
  if (!errors.empty()) return errors;
  return Ok{};
}

Status precheckText(std::string_view text, const std::string& file) {
  if (text.size() > limits::kJsonBytes)
    return makeError(ErrorId::json_too_large, SourceLoc{file, 1, 1},
                     "JSON text is " + std::to_string(text.size()) + " bytes, above the limit of " +
                         std::to_string(limits::kJsonBytes));
  if (const size_t nul = text.find('\0'); nul != std::string_view::npos)
    return makeError(ErrorId::json_nul_byte, LineIndex(text).at(nul, file),
                     "NUL byte in JSON text (write it as \\u0000 inside a string)");
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth + 1)
        return makeError(ErrorId::json_too_deep, LineIndex(text).at(i, file),
                         "JSON nesting is deeper than " + std::to_string(kMaxDepth) + " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return Ok{};
}

size_t tokenStart(std::string_view text, size_t offset) {
  size_t pos = skipBom(text);
  while (pos < text.size()) {
    while (pos < text.size() && isSpace(text[pos])) ++pos;
    if (pos > offset || pos >= text.size()) break;
    const size_t start = pos;
    const char c = text[pos];
    if (c == '"') {
      pos = skipString(text, pos);
    } else if (isDelimiter(c)) {
      ++pos;
    } else {
      while (pos < text.size() && !isDelimiter(text[pos])) ++pos;
    }
    if (offset < pos) return start;
  }
  return offset;
}

}  // namespace fx::json
