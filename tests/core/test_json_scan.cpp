// Source locations of JSON values: line:col of nested values and keys, UTF-8 columns, CRLF, BOM,
// pointer escaping, duplicate keys and the nesting limit.
#include <doctest/doctest.h>

#include <string>

#include "engine/core/error_ids.h"
#include "engine/core/json_doc.h"
#include "engine/core/json_scan.h"

using fx::SourceLoc;
using fx::json::Document;

namespace {

std::string lc(const SourceLoc& loc) {
  return std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

Document parse(const std::string& text) {
  auto doc = Document::parse(text, "t.json");
  REQUIRE_MESSAGE(doc.ok(), fx::errorText(doc));
  return doc.value();
}

}  // namespace

TEST_CASE("json scan: nested values and keys have their line:col") {
  const Document doc = parse(
      "{\n"
      "  \"passes\": [\n"
      "    {\"name\": \"a\", \"reads\": [\"x\", \"y\"]},\n"
      "    {\"name\": \"b\",\n"
      "     \"reads\": [ 1,\n"
      "        {\"deep\": null} ]}\n"
      "  ],\n"
      "  \"n\": -1.5e3\n"
      "}\n");
  CHECK(lc(doc.loc("")) == "1:1");
  CHECK(lc(doc.loc("/passes")) == "2:13");
  CHECK(lc(doc.loc("/passes/0")) == "3:5");
  CHECK(lc(doc.loc("/passes/0/name")) == "3:14");
  CHECK(lc(doc.loc("/passes/0/reads/0")) == "3:29");
  CHECK(lc(doc.loc("/passes/0/reads/1")) == "3:34");
  CHECK(lc(doc.loc("/passes/1/reads/0")) == "5:17");
  CHECK(lc(doc.loc("/passes/1/reads/1")) == "6:9");
  CHECK(lc(doc.loc("/passes/1/reads/1/deep")) == "6:18");
  CHECK(lc(doc.loc("/n")) == "8:8");

  const auto reads = doc.root().find("passes")->at(0).find("reads");
  REQUIRE(reads);
  CHECK(lc(reads->keyLoc()) == "3:19");
  CHECK(lc(reads->loc()) == "3:28");
  CHECK(lc(reads->at(1).keyLoc()) == "3:34");  // array elements: the value itself
  CHECK(reads->at(1).pointer() == "/passes/0/reads/1");
  CHECK(reads->at(1).label() == "reads[1]");
}

TEST_CASE("json scan: unknown pointers give just the file") {
  const Document doc = parse("{\"a\": 1}");
  const SourceLoc loc = doc.loc("/nope");
  CHECK(loc.file == "t.json");
  CHECK(loc.line == 0);
}

TEST_CASE("json scan: columns count UTF-8 code points") {
  // "é" is 2 bytes, "€" 3 and "😀" 4; each is one column.
  const Document doc = parse("{\"é€😀\": \"ü\", \"b\": 2}");
  CHECK(lc(doc.loc("/é€😀")) == "1:9");
  CHECK(lc(doc.loc("/b")) == "1:19");
  CHECK(lc(doc.root().find("b")->keyLoc()) == "1:14");
}

TEST_CASE("json scan: CRLF line endings and a byte order mark") {
  const Document crlf = parse("{\r\n  \"a\": [\r\n    1,\r\n    true\r\n  ]\r\n}\r\n");
  CHECK(lc(crlf.loc("/a")) == "2:8");
  CHECK(lc(crlf.loc("/a/0")) == "3:5");
  CHECK(lc(crlf.loc("/a/1")) == "4:5");

  const Document bom = parse("\xEF\xBB\xBF{\"a\": 1}");
  CHECK(lc(bom.loc("")) == "1:1");
  CHECK(lc(bom.loc("/a")) == "1:7");
}

TEST_CASE("json scan: keys with '/', '~' and escapes map to RFC 6901 pointers") {
  const Document doc = parse("{\"bloom/bright\": {\"a~b\": 1}, \"\\u0041\": 2}");
  CHECK(lc(doc.loc("/bloom~1bright")) == "1:18");
  CHECK(lc(doc.loc("/bloom~1bright/a~0b")) == "1:26");
  CHECK(lc(doc.loc("/A")) == "1:40");
  const auto member = doc.root().find("bloom/bright");
  REQUIRE(member);
  CHECK(member->pointer() == "/bloom~1bright");
  CHECK(member->key() == "bloom/bright");
  CHECK(fx::json::pointerAppend("/x", "a/b~c") == "/x/a~1b~0c");
}

TEST_CASE("json scan: children keep file order and labels") {
  const Document doc = parse("{\"z\": 1, \"a\": [10, 20], \"m\": {}}");
  const auto children = doc.root().children();
  REQUIRE(children.size() == 3);
  CHECK(children[0].key() == "z");
  CHECK(children[1].key() == "a");
  CHECK(children[2].key() == "m");
  CHECK(children[1].at(1).label() == "a[1]");
  CHECK(children[1].at(1).value() == 20);
  CHECK(children[1].children().size() == 2);
  CHECK(children[0].children().empty());
  CHECK_FALSE(children[1].find("x"));  // find on an array
}

TEST_CASE("json scan: nodes keep their document alive") {
  auto node = [] { return parse("{\"a\": {\"b\": 7}}").root().find("a")->find("b"); }();
  REQUIRE(node);
  CHECK(node->value() == 7);
  CHECK(lc(node->loc()) == "1:13");
}

TEST_CASE("json scan: duplicate keys are errors at the second key") {
  auto doc =
      Document::parse("{\n  \"a\": 1,\n  \"b\": {\"x\": 1, \"x\": 2},\n  \"a\": 3\n}", "d.json");
  REQUIRE_FALSE(doc.ok());
  REQUIRE(doc.errors().size() == 2);
  CHECK(doc.errors()[0].str() ==
        "d.json:3:17: error: duplicate key 'x' (first defined at line 3, column 9)");
  CHECK(doc.errors()[1].str() ==
        "d.json:4:3: error: duplicate key 'a' (first defined at line 2, column 3)");
  CHECK(doc.errors()[0].id == fx::ErrorId::json_duplicate_key);
  CHECK(doc.errors()[1].id == fx::ErrorId::json_duplicate_key);
}

TEST_CASE("json scan: equal keys in different objects are fine") {
  CHECK(Document::parse("[{\"a\": 1}, {\"a\": 2}, {\"b\": {\"a\": 3}}]", "t.json").ok());
}

TEST_CASE("json scan: nesting deeper than the limit is an error, not a stack overflow") {
  const int depth = fx::json::kMaxDepth + 10;
  const std::string text = std::string(size_t(depth), '[') + std::string(size_t(depth), ']');
  auto doc = Document::parse(text, "deep.json");
  REQUIRE_FALSE(doc.ok());
  CHECK(doc.error().message == "JSON nesting is deeper than 256 levels");
  CHECK(doc.error().id == fx::ErrorId::json_too_deep);
  CHECK(doc.error().loc.col == fx::json::kMaxDepth + 2);
  CHECK(Document::parse(std::string(100, '[') + std::string(100, ']'), "ok.json").ok());
}

TEST_CASE("json scan: line index at edges") {
  const std::string text = "ab\ncd\n";
  fx::json::LineIndex index(text);
  CHECK(lc(index.at(0, "f")) == "1:1");
  CHECK(lc(index.at(2, "f")) == "1:3");  // the '\n' itself
  CHECK(lc(index.at(3, "f")) == "2:1");
  CHECK(lc(index.at(6, "f")) == "3:1");    // end of text
  CHECK(lc(index.at(999, "f")) == "3:1");  // clamped
}

TEST_CASE("json scan: token starts") {
  const std::string text = "{\"key\": tru, \"s\": \"a\\\"b\"}";
  CHECK(fx::json::tokenStart(text, 10) == 8);   // inside "tru"
  CHECK(fx::json::tokenStart(text, 3) == 1);    // inside "key"
  CHECK(fx::json::tokenStart(text, 22) == 18);  // inside a string with an escaped quote
  CHECK(fx::json::tokenStart(text, 7) == 7);    // whitespace: itself
}
