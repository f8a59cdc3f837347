// The one entry point from a chain to its expansion (engine/effect/chain_load.h): a chain held
// in memory, as text or as a document, is reported at the path it is given and at the lines of
// its text, and its relative paths start at that path's folder, as if it were that file.
#include <doctest/doctest.h>

#include <string>

#include "engine/effect/chain_load.h"
#include "tests/effect/effect_test_util.h"

using namespace fx;
using namespace fx::effect;

namespace {

const std::string kUserPath = "/home/user/looks/chain.json";

Result<ExpandedChain> fromText(const std::string& text) {
  return loadAndExpandChain(ChainSource::text(text, kUserPath),
                            fx::effect::test::fixtureSearchPath());
}

}  // namespace

TEST_CASE("chain load: errors of a chain in memory name the given path at the text's line") {
  SUBCASE("an unknown effect") {
    auto out = fromText(
        "{\n  \"effects\": [\n    {\"effect\": \"glow\"},\n    {\"effect\": \"nope\"}\n]}");
    REQUIRE_FALSE(out.ok());
    CHECK(out.error().loc.file == kUserPath);
    CHECK(out.error().loc.line == 4);
    CHECK(out.error().loc.col == 16);  // at the "effect" value
  }
  SUBCASE("an unknown parameter") {
    auto out =
        fromText("{\"effects\": [\n  {\"effect\": \"glow\",\n   \"params\": {\"radius\": 2}}]}");
    REQUIRE_FALSE(out.ok());
    CHECK(out.error().loc.file == kUserPath);
    CHECK(out.error().loc.line == 3);
  }
  SUBCASE("a syntax error") {
    auto out = fromText("{\"effects\": [\n  {\"effect\": }]}");
    REQUIRE_FALSE(out.ok());
    CHECK(out.error().loc.file == kUserPath);
    CHECK(out.error().loc.line == 2);
  }
  SUBCASE("a parsed document: the same, at its own path") {
    auto doc = json::Document::parse("{\"effects\": [\n\n  {\"effect\": \"nope\"}]}", kUserPath);
    REQUIRE(doc.ok());
    auto out = loadAndExpandChain(ChainSource::document(doc.value()),
                                  fx::effect::test::fixtureSearchPath());
    REQUIRE_FALSE(out.ok());
    CHECK(out.error().loc.file == kUserPath);
    CHECK(out.error().loc.line == 3);
  }
}

TEST_CASE("chain load: warnings at the text's line, relative paths from the given path's folder") {
  auto out = fromText(R"({"input": "../images/in.png", "effects": [
    {"effect": "glow", "params": {"intensity": 9}}]})");
  REQUIRE_MESSAGE(out.ok(), errorText(out));
  REQUIRE(out->warnings.size() == 1);
  CHECK(out->warnings[0].loc.file == kUserPath);
  CHECK(out->warnings[0].loc.line == 2);
  CHECK(out->inputImage == "/home/user/images/in.png");
  CHECK(out->files.front() == kUserPath);
}

TEST_CASE("chain load: a file and its text in memory expand alike") {
  const std::string path = fx::effect::test::fixture("chains/glow.chain.json");
  auto fromFile = loadAndExpandChain(path, {});
  auto text = json::readTextFile(path);
  REQUIRE(text.ok());
  auto fromMemory = loadAndExpandChain(ChainSource::text(text.value(), path), {});
  REQUIRE_MESSAGE(fromFile.ok(), errorText(fromFile));
  REQUIRE_MESSAGE(fromMemory.ok(), errorText(fromMemory));
  REQUIRE(fromFile->graph.passes.size() == fromMemory->graph.passes.size());
  for (size_t k = 0; k < fromFile->graph.passes.size(); ++k)
    CHECK(fromFile->graph.passes[k].name == fromMemory->graph.passes[k].name);
  CHECK(fromFile->inputImage == fromMemory->inputImage);
  CHECK(fromFile->files == fromMemory->files);

  auto read = readChain(ChainSource::file(path));
  REQUIRE(read.ok());
  CHECK(read->entries.size() == 2);
  CHECK(read->entries[1].loc.line == 9);  // parsed, not resolved: the params are still nodes
  CHECK_FALSE(read->entries[0].paramNodes.empty());
}
