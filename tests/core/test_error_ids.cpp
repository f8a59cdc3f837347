// The error catalogue (engine/core/error_ids.h): its names are unique and are the header's, and
// errors carry the id they were raised with, the way sokol_gfx's tests assert its log items.
#include <doctest/doctest.h>

#include <set>
#include <string>
#include <string_view>

#include "engine/core/error_ids.h"

using namespace fx;

TEST_CASE("error ids: every id has a unique snake_case name and a summary") {
  std::set<std::string_view> names;
  for (int i = 0; i < kErrorIdCount; ++i) {
    const std::string_view name = errorIdName(ErrorId(i));
    CAPTURE(i);
    CAPTURE(std::string(name));
    CHECK_FALSE(name.empty());
    CHECK(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos);
    CHECK_FALSE(errorIdSummary(ErrorId(i)).empty());
    CHECK(names.insert(name).second);
  }
  CHECK(names.size() == size_t(kErrorIdCount));
}

TEST_CASE("error ids: the names are the header's, in its order") {
  CHECK(errorIdName(ErrorId::generic) == "generic");
  CHECK(int(ErrorId::generic) == 0);
  CHECK(errorIdName(ErrorId::json_syntax) == "json_syntax");
  CHECK(errorIdName(ErrorId::json_unknown_key) == "json_unknown_key");
  CHECK(errorIdName(ErrorId::size_mixed) == "size_mixed");
  CHECK(errorIdName(ErrorId::graph_cycle) == "graph_cycle");
  CHECK(errorIdName(ErrorId::effect_size_of_texture) == "effect_size_of_texture");
  CHECK(errorIdName(ErrorId::gltf_load_failed) == "gltf_load_failed");
  CHECK(int(ErrorId::gltf_load_failed) == kErrorIdCount - 1);  // the last entry
  CHECK(errorIdSummary(ErrorId::json_syntax) == "the text is not valid JSON");
  // Outside the catalogue: no name rather than a read past the table.
  CHECK(errorIdName(ErrorId(kErrorIdCount)).empty());
  CHECK(errorIdSummary(ErrorId(kErrorIdCount)).empty());
}

TEST_CASE("error ids: an error keeps the id it was made with; without one it is generic") {
  const Error plain = makeError(SourceLoc{"f.json", 2, 3}, "something");
  CHECK(plain.id == ErrorId::generic);
  const Error named = makeError(ErrorId::json_type, SourceLoc{"f.json", 2, 3}, "expected a string");
  CHECK(named.id == ErrorId::json_type);
  CHECK(named.str() == "f.json:2:3: error: expected a string");  // the id is not printed
  CHECK(Error{}.id == ErrorId::generic);
}
