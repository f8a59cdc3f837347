// Checked readers for loaders: typed getters, key checks with suggestions, required members,
// choices, error collection; plus the name suggestions and the pretty writer they rely on.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "engine/core/json_read.h"
#include "engine/core/json_write.h"
#include "engine/core/names.h"
#include "tests/error_id_lists.h"

using namespace fx::json;

namespace {

Node root(const std::string& text) {
  auto doc = Document::parse(text, "r.json");
  REQUIRE_MESSAGE(doc.ok(), fx::errorText(doc));
  return doc->root();
}

Node member(const std::string& text, const char* key) {
  auto node = root(text).find(key);
  REQUIRE(node);
  return *node;
}

template <class T>
std::string err(const fx::Result<T>& r) {
  REQUIRE_FALSE(r.ok());
  return fx::formatErrors(r.errors());
}

template <class T>
std::vector<std::string> ids(const fx::Result<T>& r) {
  REQUIRE_FALSE(r.ok());
  return fx::test::errorIds(r);
}

}  // namespace

TEST_CASE("json read: each reader's errors carry its catalogue id") {
  using Lines = std::vector<std::string>;
  CHECK(ids(get<std::string>(member("{\"name\": 3}", "name"))) == Lines{"r.json:1:10: json_type"});
  CHECK(ids(expectObject(root("[1]"))) == Lines{"r.json:1:1: json_type"});
  CHECK(ids(getInt(member("{\"w\": 0}", "w"), 1, 16384)) == Lines{"r.json:1:7: json_out_of_range"});
  CHECK(ids(getInt(member("{\"w\": 1.5}", "w"), 1, 16384)) == Lines{"r.json:1:7: json_type"});
  const std::vector<std::string_view> allowed = {"name"};
  CHECK(ids(checkKeys(root("{\"name\": 1,\n \"nmae\": 2}"), allowed, "pass")) ==
        Lines{"r.json:2:2: json_unknown_key"});
  CHECK(ids(require(root("{}"), "name", "pass")) == Lines{"r.json:1:1: json_missing_key"});
  const std::vector<std::string_view> kinds = {"scene", "mask"};
  CHECK(ids(getChoice(member("{\"k\": \"mesh\"}", "k"), kinds, "kind")) ==
        Lines{"r.json:1:7: json_unknown_choice"});
}

TEST_CASE("json read: typed getters accept their type") {
  const Node obj = root(
      "{\"s\": \"x\", \"b\": true, \"d\": 0.25, \"i\": -3, \"f\": 4.0, \"l\": [\"a\", \"b\"]}");
  CHECK(get<std::string>(*obj.find("s")).value() == "x");
  CHECK(get<bool>(*obj.find("b")).value());
  CHECK(get<double>(*obj.find("d")).value() == 0.25);
  CHECK(get<double>(*obj.find("i")).value() == -3.0);
  CHECK(get<int>(*obj.find("i")).value() == -3);
  CHECK(get<int>(*obj.find("f")).value() == 4);  // an integral float is an integer
  CHECK(get<int64_t>(*obj.find("i")).value() == -3);
  CHECK(get<std::vector<std::string>>(*obj.find("l")).value() ==
        std::vector<std::string>{"a", "b"});
}

TEST_CASE("json read: wrong types say what was expected and what was found, where") {
  CHECK(err(get<std::string>(member("{\"name\": 3}", "name"))) ==
        "r.json:1:10: error: expected a string for 'name', got a number (3)\n");
  CHECK(err(get<bool>(member("{\"on\": \"yes\"}", "on"))) ==
        "r.json:1:8: error: expected a boolean for 'on', got a string (\"yes\")\n");
  CHECK(err(get<double>(member("{\"x\": [1]}", "x"))) ==
        "r.json:1:7: error: expected a number for 'x', got an array\n");
  CHECK(err(get<int>(member("{\"n\": 2.5}", "n"))) ==
        "r.json:1:7: error: expected an integer for 'n', got a number (2.5)\n");
  CHECK(err(get<int>(member("{\"n\": 3000000000}", "n"))) ==
        "r.json:1:7: error: expected an integer that fits in 32 bits for 'n', got a number "
        "(3000000000)\n");
  CHECK(err(get<std::string>(member("{\"n\": null}", "n"))) ==
        "r.json:1:7: error: expected a string for 'n', got null\n");
  CHECK(err(expectObject(root("[1]"))) == "r.json:1:1: error: expected an object, got an array\n");
  CHECK(err(expectArray(member("{\"a\": {}}", "a"))) ==
        "r.json:1:7: error: expected an array for 'a', got an object\n");
}

TEST_CASE("json read: long strings are shortened in messages") {
  const std::string e = err(get<int>(member("{\"n\": \"" + std::string(100, 'x') + "\"}", "n")));
  CHECK(e.find("got a string (\"xxxxxxxxxxxxxxxxxxxxxxxxxxx...\")") != std::string::npos);
}

TEST_CASE("json read: every bad element of a string list is reported at the element") {
  CHECK(err(get<std::vector<std::string>>(member("{\"reads\": [\"a\", 1,\n  false]}", "reads"))) ==
        "r.json:1:17: error: expected a string for 'reads[1]', got a number (1)\n"
        "r.json:2:3: error: expected a string for 'reads[2]', got a boolean (false)\n");
  CHECK(err(get<std::vector<std::string>>(member("{\"reads\": \"a\"}", "reads"))) ==
        "r.json:1:11: error: expected an array of strings for 'reads', got a string (\"a\")\n");
}

TEST_CASE("json read: integer ranges") {
  CHECK(getInt(member("{\"w\": 16}", "w"), 1, 100).value() == 16);
  CHECK(err(getInt(member("{\"w\": 0}", "w"), 1, 16384)) ==
        "r.json:1:7: error: 'w' must be between 1 and 16384, got 0\n");
  CHECK(err(getInt(member("{\"w\": \"big\"}", "w"), 1, 16384)) ==
        "r.json:1:7: error: expected an integer for 'w', got a string (\"big\")\n");
}

TEST_CASE("json read: unknown keys suggest the nearest allowed key") {
  const Node pass = root("{\"name\": \"blur\",\n \"raeds\": [], \"wirtes\": [], \"zzz\": 1}");
  const std::vector<std::string_view> allowed = {"name", "kind", "reads", "writes"};
  CHECK(err(checkKeys(pass, allowed, "pass 'blur'")) ==
        "r.json:2:2: error: unknown key 'raeds' in pass 'blur'; did you mean 'reads'?\n"
        "r.json:2:15: error: unknown key 'wirtes' in pass 'blur'; did you mean 'writes'?\n"
        "r.json:2:29: error: unknown key 'zzz' in pass 'blur'; expected one of 'name', 'kind', "
        "'reads', 'writes'\n");
  CHECK(checkKeys(root("{\"name\": 1, \"kind\": 2}"), allowed, "pass").ok());
  CHECK(checkKeys(root("[1, 2]"), allowed, "pass").ok());  // not an object: nothing to check
}

TEST_CASE("json read: required members") {
  const Node pass = root("{\n  \"kind\": \"scene\"\n}");
  CHECK(err(require(pass, "name", "pass")) ==
        "r.json:1:1: error: pass is missing required key 'name'\n");
  CHECK(err(getRequired<std::string>(pass, "name", "pass")) ==
        "r.json:1:1: error: pass is missing required key 'name'\n");
  CHECK(getRequired<std::string>(pass, "kind", "pass").value() == "scene");
  CHECK(getOr<std::string>(pass, "effect", "none").value() == "none");
  CHECK(getOr(pass, "side_effect", true).value());
  CHECK(err(getOr(pass, "kind", false)) ==
        "r.json:2:11: error: expected a boolean for 'kind', got a string (\"scene\")\n");
}

TEST_CASE("json read: choices") {
  const std::vector<std::string_view> kinds = {"scene", "mask", "fullscreen", "masked"};
  CHECK(getChoice(member("{\"k\": \"mask\"}", "k"), kinds, "kind").value() == 1);
  CHECK(err(getChoice(member("{\"k\": \"fulscreen\"}", "k"), kinds, "kind")) ==
        "r.json:1:7: error: unknown kind 'fulscreen'; did you mean 'fullscreen'?\n");
  CHECK(err(getChoice(member("{\"k\": \"blit\"}", "k"), kinds, "kind")) ==
        "r.json:1:7: error: unknown kind 'blit'; expected one of 'scene', 'mask', 'fullscreen', "
        "'masked'\n");
  CHECK(err(getChoice(member("{\"k\": 2}", "k"), kinds, "kind")) ==
        "r.json:1:7: error: expected a string for 'k', got a number (2)\n");
}

TEST_CASE("json read: a collector keeps good values and sorts errors by position") {
  const Node obj = root("{\"a\": 1,\n \"b\": \"x\",\n \"c\": true}");
  Collector c;
  const auto c1 = c.take(get<bool>(*obj.find("c")));
  const auto a = c.take(get<std::string>(*obj.find("a")));
  const auto b = c.take(get<std::string>(*obj.find("b")));
  CHECK(c.check(fx::Status(fx::Ok{})));
  CHECK_FALSE(c.check(expectArray(*obj.find("c"))));
  REQUIRE(c1);
  CHECK(*c1);
  CHECK_FALSE(a);
  CHECK(b == std::string("x"));
  CHECK_FALSE(c.ok());
  const fx::Errors errors = c.release();
  REQUIRE(errors.size() == 2);
  CHECK(errors[0].loc.line == 1);
  CHECK(errors[1].loc.line == 3);
}

TEST_CASE("names: edit distance counts transpositions and ignores case") {
  CHECK(fx::editDistance("reads", "reads") == 0);
  CHECK(fx::editDistance("raeds", "reads") == 1);
  CHECK(fx::editDistance("RGBA16F", "rgba16f") == 0);
  CHECK(fx::editDistance("", "abc") == 3);
  CHECK(fx::editDistance("kitten", "sitting") == 3);
}

TEST_CASE("names: suggestions only when plausible") {
  const std::vector<std::string_view> keys = {"format", "size", "history"};
  CHECK(fx::closestName("fromat", keys) == std::string("format"));
  CHECK(fx::closestName("histroy", keys) == std::string("history"));
  CHECK(fx::closestName("sise", keys) == std::string("size"));
  CHECK_FALSE(fx::closestName("colour", keys));
  CHECK_FALSE(fx::closestName("format", keys));  // exact: nothing to suggest
  CHECK(fx::didYouMean("RGBA8", std::vector<std::string>{"rgba8", "r8"}) ==
        "; did you mean 'rgba8'?");
  CHECK(fx::didYouMean("qqq", keys).empty());
  CHECK(fx::quotedList({"a", "b"}) == "'a', 'b'");
}

TEST_CASE("json write: pretty output keeps scalar lists on one line") {
  Value v = Value::object();
  v["size"] = {1920, 1080};
  v["empty"] = Value::array();
  v["obj"] = Value::object();
  v["list"] = Value::array({Value::object({{"name", "a"}, {"x", 0.5}})});
  v["s"] = "é\"";
  CHECK(dumpPretty(v) ==
        "{\n"
        "  \"size\": [1920, 1080],\n"
        "  \"empty\": [],\n"
        "  \"obj\": {},\n"
        "  \"list\": [\n"
        "    {\n"
        "      \"name\": \"a\",\n"
        "      \"x\": 0.5\n"
        "    }\n"
        "  ],\n"
        "  \"s\": \"é\\\"\"\n"
        "}\n");
  // A list that would run past the width breaks one element per line.
  Value wide = Value::object();
  wide["names"] = Value::array({std::string(40, 'a'), std::string(40, 'b')});
  CHECK(dumpPretty(wide, 60) == "{\n  \"names\": [\n    \"" + std::string(40, 'a') + "\",\n    \"" +
                                    std::string(40, 'b') + "\"\n  ]\n}\n");
  CHECK(dumpPretty(Value::parse("[1, [2, 3]]")) == "[\n  1,\n  [2, 3]\n]\n");
}
