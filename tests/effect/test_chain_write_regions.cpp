// Chain masks and area entries survive a save (engine/effect/chain_write.h), as the viewer
// writes them.
#include <doctest/doctest.h>

#include "engine/effect/chain_write.h"
#include "tests/cli_runner.h"
#include "tests/effect/effect_test_util.h"

using namespace fx;
using namespace fx::effect;

TEST_CASE("chain write: masks and areas round-trip, and a second save is byte-identical") {
  const std::string first = fx::test::writeScratch("regions.json", R"({
    "masks": {"quad": {"polygons": [[[0, 0, -2], [1, 0, -2], [1, 1.25, -2], [0, 1, -2]]]}},
    "effects": [
      {"effect": "glow", "mask": "quad"},
      {"effect": "glow", "area": {"center": [0.5, 1, -3], "size": 0.35}},
      {"effect": "glow", "area": {"center": [0, 0, 0], "size": [1, 2, 3]}}]})");
  EffectLibrary lib(effect::test::fixtureSearchPath());
  auto chain = readChain(ChainSource::file(first));
  REQUIRE(chain.ok());
  const std::string saved = first + ".saved.json";
  REQUIRE(writeChainFile(chain.value(), saved, lib).ok());
  auto again = readChain(ChainSource::file(saved));
  REQUIRE(again.ok());
  REQUIRE(again->masks.size() == 1);
  CHECK(again->masks[0].name == "quad");
  CHECK(again->masks[0].polygons == chain->masks[0].polygons);
  CHECK(again->masks[0].triangles == chain->masks[0].triangles);
  REQUIRE(again->entries.size() == 3);
  CHECK(again->entries[0].mask == "quad");
  REQUIRE(again->entries[1].area);
  CHECK(again->entries[1].area->center == chain->entries[1].area->center);
  CHECK(again->entries[1].area->size == std::array<float, 3>{0.35f, 0.35f, 0.35f});
  REQUIRE(again->entries[2].area);
  CHECK(again->entries[2].area->size == std::array<float, 3>{1, 2, 3});
  const std::string text = fx::test::readFile(saved);
  CHECK(text.find("\"size\": 0.35") != std::string::npos);  // a cube is written as its edge
  const std::string twice = first + ".twice.json";
  REQUIRE(writeChainFile(again.value(), twice, lib).ok());
  CHECK(fx::test::readFile(twice) == text);
}
