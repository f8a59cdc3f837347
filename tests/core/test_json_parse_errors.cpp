// nlohmann's parse errors, turned into `file:line:col: error: message` at the offending token.
// The wording is what this file tests, so its checks are full messages; each error's catalogue id
// is checked too (json_syntax, or json_number_range for numbers beyond a double).
#include <doctest/doctest.h>

#include <string>

#include "engine/core/error_ids.h"
#include "engine/core/json_doc.h"

using fx::ErrorId;

namespace {

std::string parseError(const std::string& text, ErrorId id = ErrorId::json_syntax) {
  auto doc = fx::json::Document::parse(text, "f.json");
  if (doc.ok()) return "parsed";
  REQUIRE(doc.errors().size() == 1);
  CHECK(doc.error().id == id);
  return doc.error().str();
}

}  // namespace

TEST_CASE("json errors: a missing value points at the token that came instead") {
  CHECK(parseError("{\"a\": }") == "f.json:1:7: error: unexpected '}'; expected a value");
  CHECK(parseError("{\n  \"a\":\n    ]\n}") ==
        "f.json:3:5: error: unexpected ']'; expected a value");
}

TEST_CASE("json errors: trailing commas say so") {
  CHECK(parseError("{\"a\": 1,\n}") ==
        "f.json:2:1: error: unexpected '}'; expected a key in double quotes (JSON does not allow "
        "a trailing comma)");
  CHECK(parseError("[1, 2,\n   ]") ==
        "f.json:2:4: error: unexpected ']'; expected a value (JSON does not allow a trailing "
        "comma)");
}

TEST_CASE("json errors: missing separators") {
  CHECK(parseError("{\"a\" 1}") == "f.json:1:6: error: unexpected number; expected ':'");
  CHECK(parseError("{\"a\": 1 \"b\": 2}") == "f.json:1:9: error: unexpected string; expected '}'");
  CHECK(parseError("[1 2]") == "f.json:1:4: error: unexpected number; expected ']'");
  // A multi-character token is reported at its start, not where the lexer finished it.
  CHECK(parseError("{\"a\": 1,\n \"b\" \"long string\"}") ==
        "f.json:2:6: error: unexpected string; expected ':'");
  CHECK(parseError("{\"a\": [1, true false]}") ==
        "f.json:1:16: error: unexpected 'false'; expected ']'");
}

TEST_CASE("json errors: end of input points just after the last token") {
  CHECK(parseError("[1, 2") == "f.json:1:6: error: unexpected end of input; expected ']'");
  CHECK(parseError("{\"a\": [1,\n  2\n\n\n") ==
        "f.json:2:4: error: unexpected end of input; expected ']'");
  CHECK(parseError("") == "f.json:1:1: error: unexpected end of input; expected a value");
  CHECK(parseError("  \n ") == "f.json:1:1: error: unexpected end of input; expected a value");
}

TEST_CASE("json errors: invalid literals are quoted from the text") {
  CHECK(parseError("{\"a\": tru}") == "f.json:1:7: error: invalid literal 'tru'");
  CHECK(parseError("{\"a\":\n  nul }") == "f.json:2:3: error: invalid literal 'nul'");
  CHECK(parseError("{\"a\": yes}") == "f.json:1:7: error: invalid literal 'yes'");
  CHECK(parseError("{\"a\": 1} x") ==
        "f.json:1:10: error: invalid literal 'x'; expected end of input");
}

TEST_CASE("json errors: common non-JSON habits get a hint") {
  CHECK(parseError("{'a': 1}") ==
        "f.json:1:2: error: single quotes are not allowed in JSON; use double quotes");
  CHECK(parseError("{\n  // comment\n  \"a\": 1\n}") ==
        "f.json:2:3: error: comments are not allowed in JSON");
}

TEST_CASE("json errors: bad strings point at the bad character") {
  CHECK(parseError("{\"a\": \"x\ny\"}") ==
        "f.json:1:9: error: invalid string: control character U+000A (LF) must be escaped to "
        "\\u000A or \\n (is a closing quote missing?)");
  CHECK(parseError("{\"a\": \"\\q\"}") ==
        "f.json:1:9: error: invalid string: forbidden character after backslash");
}

TEST_CASE("json errors: columns count code points, lines count CRLF") {
  CHECK(parseError("{\"é€\": }") == "f.json:1:8: error: unexpected '}'; expected a value");
  CHECK(parseError("{\r\n  \"a\": 1,\r\n  \"b\" 2\r\n}") ==
        "f.json:3:7: error: unexpected number; expected ':'");
}

TEST_CASE("json errors: numbers beyond a double") {
  CHECK(parseError("{\"a\":\n 1e999}", ErrorId::json_number_range) ==
        "f.json:2:2: error: number 1e999 is out of range for a double");
}

TEST_CASE("json errors: missing files and directories") {
  auto missing = fx::json::Document::load("/nonexistent/dir/x.json");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().str() ==
        "/nonexistent/dir/x.json: error: cannot open file: No such file or directory");
  CHECK(missing.error().id == ErrorId::file_unreadable);
  auto dir = fx::json::Document::load(FXGRAPH_SOURCE_DIR);
  REQUIRE_FALSE(dir.ok());
  CHECK(dir.error().message == "cannot read file: it is a directory");
  CHECK(dir.error().id == ErrorId::file_unreadable);
}

TEST_CASE("json errors: parseErrorAt strips nlohmann's prefix") {
  const fx::Error e = fx::json::parseErrorAt(
      "[1,]", "p.json", 3,
      "[json.exception.parse_error.101] parse error at line 1, column 4: syntax error while "
      "parsing value - unexpected ']'; expected '[', '{', or a literal");
  CHECK(e.str() ==
        "p.json:1:4: error: unexpected ']'; expected a value (JSON does not allow a "
        "trailing comma)");
  CHECK(e.id == ErrorId::json_syntax);
}

TEST_CASE("json errors: a broken string or number in a key position says only what is broken") {
  CHECK(parseError("{\"a\": 1, \"b\\x\": 2}") ==
        "f.json:1:13: error: invalid string: forbidden character after backslash");
  CHECK(parseError("{\"a\": 1.}") == "f.json:1:9: error: invalid number; expected digit after '.'");
  CHECK(parseError("{a: 1}") ==
        "f.json:1:2: error: invalid literal 'a'; expected a key in double quotes");
}
