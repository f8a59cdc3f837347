// Turns nlohmann's parse_error text into a message a user can act on, at the right line:col.
//
//   "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while
//    parsing value - unexpected '}'; expected '[', '{', or a literal"
// becomes, at the '}':
//   "unexpected '}'; expected a value"
#include <string>
#include <string_view>

#include "engine/core/error_ids.h"
#include "engine/core/json_doc.h"
#include "engine/core/json_scan.h"

namespace fx::json {
namespace {

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

void replaceAll(std::string& s, std::string_view from, std::string_view to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
}

bool isWordChar(char c) { return !isDelimiter(c); }

// "syntax error while parsing value - unexpected '}'; ..." -> "unexpected '}'; ..."
std::string detailOf(const std::string& what) {
  std::string s = what;
  if (startsWith(s, "[json.exception.")) s = s.substr(s.find("] ") + 2);
  if (startsWith(s, "parse error")) {
    const size_t colon = s.find(": ");
    if (colon != std::string::npos) s = s.substr(colon + 2);
  }
  if (startsWith(s, "syntax error while parsing ")) {
    const size_t dash = s.find(" - ");
    if (dash != std::string::npos) s = s.substr(dash + 3);
  }
  // "; last read: '<token>'" repeats the text badly (escaped, often truncated); drop it.
  const size_t lastRead = s.find("; last read: '");
  if (lastRead != std::string::npos) {
    // What the parser expected next only helps when the token itself was fine; a broken string
    // or number is the whole problem.
    const size_t expected = s.find("'; expected ", lastRead);
    const bool badToken = startsWith(s, "invalid string") || startsWith(s, "invalid number");
    s = s.substr(0, lastRead) +
        (expected == std::string::npos || badToken ? "" : s.substr(expected + 1));
  }
  replaceAll(s, "; expected string literal", "; expected a key in double quotes");
  replaceAll(s, "'[', '{', or a literal", "a value");
  replaceAll(s, "number literal", "number");
  replaceAll(s, "string literal", "string");
  replaceAll(s, "true literal", "'true'");
  replaceAll(s, "false literal", "'false'");
  replaceAll(s, "null literal", "'null'");
  return s;
}

// Index just past the last non-whitespace character before `before`.
size_t lastNonSpace(std::string_view text, size_t before) {
  while (before > 0 && isSpace(text[before - 1])) --before;
  return before;
}

}  // namespace

Error parseErrorAt(std::string_view text, const std::string& file, size_t offset,
                   const std::string& nlohmannWhat) {
  offset = std::min(offset, text.size());
  std::string message = detailOf(nlohmannWhat);
  size_t at = offset;

  if (startsWith(message, "unexpected end of input")) {
    at = lastNonSpace(text, text.size());  // just after the last token, not on a blank line
  } else if (startsWith(message, "unexpected ")) {
    at = tokenStart(text, offset);
    const size_t prev = lastNonSpace(text, at);
    if ((startsWith(message, "unexpected '}'") || startsWith(message, "unexpected ']'")) &&
        prev > 0 && text[prev - 1] == ',')
      message += " (JSON does not allow a trailing comma)";
  } else if (startsWith(message, "invalid literal")) {
    // The lexer stops on the first character that breaks the literal, which may be a delimiter
    // ("tru}"): step back onto the literal itself.
    if ((at >= text.size() || !isWordChar(text[at])) && at > 0 && isWordChar(text[at - 1])) --at;
    at = tokenStart(text, at);
    size_t end = at;
    while (end < text.size() && isWordChar(text[end]) && end - at < 24) ++end;
    const std::string word(text.substr(at, end - at));
    const std::string rest = message.substr(std::string_view("invalid literal").size());
    if (startsWith(word, "'"))
      message = "single quotes are not allowed in JSON; use double quotes";
    else if (startsWith(word, "/"))
      message = "comments are not allowed in JSON";
    else
      message = "invalid literal '" + word + "'" + rest;
  } else if (message.find("control character U+000A") != std::string::npos) {
    message += " (is a closing quote missing?)";
  }
  return makeError(ErrorId::json_syntax, LineIndex(text).at(at, file), message);
}

}  // namespace fx::json
