// The object type of fx::json::Value (engine/core/json_object_map.h): insertion order, look-up
// through its hash table as it grows, and every change nlohmann makes through it.
#include <doctest/doctest.h>

#include <string>

#include "engine/core/json_doc.h"

using fx::json::Value;

TEST_CASE("json object map: keys stay in insertion order and are found at every size") {
  Value v = Value::object();
  for (int i = 999; i >= 0; --i) {
    v["k" + std::to_string(i)] = i;
    // Past the linear scan's size the hash table answers; every key so far must still be found.
    if (i % 97 == 0)
      for (int j = 999; j >= i; j -= 13) REQUIRE(v.at("k" + std::to_string(j)) == j);
  }
  REQUIRE(v.size() == 1000);
  int expected = 999;
  for (const auto& [key, value] : v.items()) {
    CHECK(key == "k" + std::to_string(expected));
    CHECK(value == expected);
    --expected;
  }
  CHECK(v.find("k1000") == v.end());
  CHECK(v.count("k500") == 1);
  CHECK(v.contains(std::string_view("k7")));
}

TEST_CASE("json object map: erase keeps the order and the look-up right") {
  Value v = Value::object();
  for (int i = 0; i < 40; ++i) v[std::to_string(i)] = i;
  CHECK(v.erase("10") == 1);
  CHECK(v.erase("10") == 0);
  v.erase(v.find("0"));
  CHECK(v.size() == 38);
  CHECK(v.begin().key() == "1");
  CHECK_FALSE(v.contains("10"));
  for (int i = 11; i < 40; ++i) CHECK(v.at(std::to_string(i)) == i);
  v["10"] = "again";  // appended at the end
  CHECK((--v.end()).key() == "10");
  CHECK(v.at("10") == "again");
}

TEST_CASE("json object map: copies, comparisons and updates behave as ordered_json's") {
  Value a = Value::parse(R"({"z": 1, "a": {"b": [1, 2]}, "m": null})");
  const Value copy = a;
  CHECK(copy == a);
  CHECK(copy.dump() == R"({"z":1,"a":{"b":[1,2]},"m":null})");
  Value reordered = Value::parse(R"({"a": {"b": [1, 2]}, "z": 1, "m": null})");
  CHECK(reordered != a);  // order is part of the value, as with ordered_json
  a.update(Value::parse(R"({"m": 3, "n": 4})"));
  CHECK(a.dump() == R"({"z":1,"a":{"b":[1,2]},"m":3,"n":4})");
  auto [it, fresh] = a.emplace("z", 9);
  CHECK_FALSE(fresh);
  CHECK(*it == 1);
  a.clear();
  CHECK(a.empty());
  a["x"] = 1;
  CHECK(a.dump() == R"({"x":1})");
}
