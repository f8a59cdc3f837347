#include "engine/core/json_scan.h"

#include <algorithm>

#include "engine/core/error_ids.h"

namespace fx::json {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

}  // namespace

size_t skipBom(std::string_view text) {
  return text.substr(0, kBom.size()) == kBom ? kBom.size() : 0;
}

size_t skipString(std::string_view text, size_t p) {
  ++p;
  while (p < text.size() && text[p] != '"') p += text[p] == '\\' ? 2 : 1;
  return std::min(p + 1, text.size());
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isDelimiter(char c) {
  return isSpace(c) || c == ',' || c == ':' || c == '[' || c == ']' || c == '{' || c == '}' ||
         c == '"';
}

namespace {

bool startsCodePoint(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }

}  // namespace

LineIndex::LineIndex(std::string_view text) : text_(text) {
  lineStarts_.reserve(size_t(std::count(text.begin(), text.end(), '\n')) + 1);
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

LineCounter::LineCounter(std::string_view text) : text_(text), offset_(skipBom(text)) {}

SourceLoc LineCounter::at(size_t offset, const std::string& file) {
  offset = std::min(offset, text_.size());
  for (; offset_ < offset; ++offset_) {
    if (text_[offset_] == '\n') {
      ++line_;
      col_ = 1;
    } else if (startsCodePoint(text_[offset_])) {
      ++col_;
    }
  }
  return SourceLoc{file, line_, col_};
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
