// Shared helpers for the effect tests: fixture paths, error lists as strings, one-shot loaders.
#pragma once

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/chain_load.h"
#include "engine/effect/effect_file.h"

#include "tests/doctest_string_lists.h"

namespace fx::effect::test {

// The test folder in the source tree; every fixture path in messages starts with it.
inline std::string testDir() { return std::string(FXGRAPH_SOURCE_DIR) + "/tests/effect"; }
inline std::string fixture(const std::string& rel) { return testDir() + "/fixtures/" + rel; }
inline std::string bad(const std::string& rel) { return testDir() + "/bad/" + rel; }

// Good effects, then the bad ones (so a chain can name a broken effect).
inline std::vector<std::string> fixtureSearchPath() {
  return {fixture("effects"), testDir() + "/bad"};
}

using fx::test::errorStrings;

inline std::vector<std::string> warningStrings(const std::vector<Warning>& warnings) {
  std::vector<std::string> out;
  for (const Warning& w : warnings) out.push_back(w.str());
  return out;
}

// An effect from text, as if read from `file` (which need not exist unless shaders are named).
inline Result<EffectDesc> effectFromText(const std::string& text,
                                         const std::string& file = "mem/effect.json") {
  auto doc = json::Document::parse(text, file);
  if (!doc) return doc.errors();
  return parseEffect(doc.value());
}

// A chain file loaded, resolved and expanded against the fixture search path.
inline Result<ExpandedChain> expandFixtureChain(const std::string& path) {
  return loadAndExpandChain(path, fixtureSearchPath());
}

// A fixture chain (fixtures/REL) expanded, or the test stops with its errors.
inline ExpandedChain expandFixture(const std::string& rel) {
  auto r = expandFixtureChain(fixture(rel));
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  return std::move(r).value();
}

}  // namespace fx::effect::test
