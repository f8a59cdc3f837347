// From a driver's (line, column) back to the user's file, line and column (glsl_source.h).
//
// Mesa's preprocessor hands the compiler one line per logical line with every run of blanks and
// comments turned into one space, a backslash-newline removed, and a comment that spans lines
// keeping what follows it on the line where it began. Its columns count that output, so the
// user's column is found by walking the user's line the same way. A macro use changes the output
// by its expansion, whose spacing Mesa does not keep either: past one, no column is given.
#include <algorithm>
#include <cctype>
#include <set>

#include "engine/effect/glsl_source.h"

namespace fx::effect {
namespace {

struct Lines {
  std::vector<std::string_view> text;  // physical lines of source.text, [0] is line 1
};

Lines splitLines(const std::string& text) {
  Lines out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.text.emplace_back(text.data() + start, end - start);
    start = end + 1;
  }
  return out;
}

bool isDirective(std::string_view l) { return l.substr(0, 6) == "#line "; }

// "#line L S" -> (L, S); (0, 0) if malformed.
std::pair<long, long> parseDirective(std::string_view l) {
  long line = 0, file = 0;
  size_t i = 6;
  while (i < l.size() && std::isdigit(static_cast<unsigned char>(l[i])) && line < 1000000000)
    line = line * 10 + (l[i++] - '0');
  while (i < l.size() && l[i] == ' ') ++i;
  while (i < l.size() && std::isdigit(static_cast<unsigned char>(l[i])) && file < 1000000000)
    file = file * 10 + (l[i++] - '0');
  return {line, file};
}

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

// Every name that is or may be a macro: the engine's, those the text #defines anywhere, and the
// predefined ones (__LINE__, GL_core_profile, ...).
bool isMacro(const std::string& name, const std::set<std::string>& defined) {
  return defined.count(name) || name.compare(0, 2, "__") == 0 || name.compare(0, 3, "GL_") == 0;
}

std::set<std::string> macroNames(const Lines& lines, const MacroList& engine) {
  std::set<std::string> names;
  for (const auto& m : engine) names.insert(m.first);
  for (std::string_view l : lines.text) {
    size_t i = l.find_first_not_of(" \t");
    if (i == std::string_view::npos || l[i] != '#') continue;
    i = l.find_first_not_of(" \t", i + 1);
    if (i == std::string_view::npos || l.substr(i, 6) != "define") continue;
    i = l.find_first_not_of(" \t", i + 6);
    size_t j = i;
    while (j < l.size() && identChar(l[j])) ++j;
    if (i != std::string_view::npos && j > i) names.emplace(l.substr(i, j - i));
  }
  return names;
}

// Whether physical line `n` (0-based) starts inside a block comment or continues the line
// before it with a backslash: then the preprocessor moved its text onto an earlier line.
bool startsMidLine(const Lines& lines, size_t n) {
  bool comment = false;
  for (size_t k = 0; k < n; ++k) {
    std::string_view l = lines.text[k];
    bool lineComment = false;
    for (size_t i = 0; i < l.size(); ++i) {
      if (comment) {
        if (l[i] == '*' && i + 1 < l.size() && l[i + 1] == '/') comment = false, ++i;
      } else if (!lineComment && l[i] == '/' && i + 1 < l.size() && l[i + 1] == '*') {
        comment = true, ++i;
      } else if (l[i] == '/' && i + 1 < l.size() && l[i + 1] == '/') {
        lineComment = true;
      }
    }
    if (k + 1 == n) return comment || (!l.empty() && l.back() == '\\');
  }
  return comment;
}

struct Position {
  size_t line = 0;  // physical, 0-based
  long col = 0;     // 1-based; 0: unknown
};

// Walks the logical line that begins at physical line `n` as Mesa's preprocessor prints it and
// returns where output column `target` comes from.
Position collapsedColumn(const Lines& lines, size_t n, long target,
                         const std::set<std::string>& macros) {
  long out = 0;  // output columns so far
  bool pendingSpace = false, comment = false;
  for (size_t k = n; k < lines.text.size(); ++k) {
    std::string_view l = lines.text[k];
    if (k > n && isDirective(l)) return {};
    bool spliced = false;
    for (size_t i = 0; i < l.size(); ++i) {
      const char c = l[i];
      if (comment) {
        if (c == '*' && i + 1 < l.size() && l[i + 1] == '/') comment = false, ++i;
        continue;
      }
      if (c == '\\' && i + 1 == l.size()) {
        spliced = true;
        break;
      }
      if (c == '/' && i + 1 < l.size() && l[i + 1] == '/') break;
      if (c == '/' && i + 1 < l.size() && l[i + 1] == '*') {
        comment = pendingSpace = true;
        ++i;
        continue;
      }
      if (blank(c)) {
        pendingSpace = true;
        continue;
      }
      if (pendingSpace && ++out == target) return {};  // the collapsed blank itself
      pendingSpace = false;
      size_t end = i + 1;
      if (identStart(c)) {
        while (end < l.size() && identChar(l[end])) ++end;
        if (isMacro(std::string(l.substr(i, end - i)), macros)) {
          // Its expansion starts here; anything after it is uncertain.
          return out + 1 == target ? Position{k, long(i) + 1} : Position{};
        }
      }
      if (target <= out + long(end - i)) return {k, long(i) + 1 + (target - out - 1)};
      out += long(end - i);
      i = end - 1;
    }
    if (!spliced && !comment) break;
    if (!spliced) pendingSpace = true;  // a comment that spans lines reads as one space
  }
  return {};
}

}  // namespace

std::string driverText(const ShaderSource& source) {
  std::string out = "#line 1 0\n";
  out.reserve(source.text.size() + 16);
  size_t start = 0, number = 1;
  while (start < source.text.size()) {
    size_t end = source.text.find('\n', start);
    if (end == std::string::npos) end = source.text.size();
    std::string_view l(source.text.data() + start, end - start);
    if (isDirective(l))
      out += "#line " + std::to_string(number + 1) + " " +
             std::to_string(parseDirective(l).second) + "\n";
    else
      out.append(l.data(), l.size()).push_back('\n');
    start = end + 1;
    ++number;
  }
  return out;
}

std::string engineLineDirective(const ShaderSource& source, int engineLine) {
  const long last = long(std::count(source.text.begin(), source.text.end(), '\n')) + 1;
  return "#line " + std::to_string(last + engineLine) + " 0\n";
}

SourceLoc userLocation(const ShaderSource& source, long line, long col, bool rawColumn,
                       const MacroList& engineMacros, std::string* text) {
  const Lines lines = splitLines(source.text);
  const long last = long(std::count(source.text.begin(), source.text.end(), '\n')) + 1;
  if (line > last) return {"", int(std::min(line - last, 1000000000L)), 0};
  if (line < 1 || size_t(line) > lines.text.size() || isDirective(lines.text[size_t(line - 1)]))
    return {};
  const size_t n = size_t(line - 1);
  size_t d = n;
  while (d > 0 && !isDirective(lines.text[d - 1])) --d;
  long fileLine = long(n - d) + 1, file = 0;
  if (d > 0) {
    const auto [l, f] = parseDirective(lines.text[d - 1]);
    fileLine = l + long(n - d);
    file = f;
  }
  if (file < 0 || size_t(file) >= source.files.size()) return {};
  SourceLoc loc{source.files[size_t(file)], int(fileLine), 0};
  if (text) *text = std::string(lines.text[n]);
  if (col <= 0 || startsMidLine(lines, n)) return loc;
  if (rawColumn) {
    if (size_t(col) <= lines.text[n].size() + 1) loc.col = int(col);
    return loc;
  }
  const Position p = collapsedColumn(lines, n, col, macroNames(lines, engineMacros));
  if (p.col > 0) {
    loc.line += int(p.line - n);
    loc.col = int(p.col);
    if (text) *text = std::string(lines.text[p.line]);
  }
  return loc;
}

}  // namespace fx::effect
