// Chain entries with "mask": the mask pass, the effect's passes and the stencil-tested
// composite (engine/effect/chain_mask.h). No GL: tests/scene_gl/test_masks.cpp runs them.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/chain_mask.h"
#include "tests/effect/effect_test_util.h"

using namespace fx;
using namespace fx::effect;
using Names = std::vector<std::string>;

namespace {

Result<ExpandedChain> expandText(const std::string& text, const Names& masks) {
  auto doc = json::Document::parse(text, "dir/c.json");
  REQUIRE(doc.ok());
  auto chain = parseChain(doc.value());
  REQUIRE(chain.ok());
  EffectLibrary lib(test::fixtureSearchPath());
  REQUIRE(resolveChain(chain.value(), lib, nullptr).ok());
  ExpandOptions options;
  options.scenePass = true;
  options.masks = masks;
  return expandChain(chain.value(), lib, options);
}

const graph::PassDesc* find(const ExpandedChain& c, const std::string& name) {
  for (const graph::PassDesc& p : c.graph.passes)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

TEST_CASE("chain mask: a masked entry adds a mask pass and a stencil-tested composite") {
  auto out =
      expandText(R"({"effects": [{"effect": "glow", "mask": "window"}]})", {"circle", "window"});
  REQUIRE(out.ok());
  const ExpandedChain& c = out.value();
  Names names;
  for (const graph::PassDesc& p : c.graph.passes) names.push_back(p.name);
  CHECK(names == Names{"scene", "glow/bright", "glow/combine", "glow/mask", "glow/composite"});
  const graph::PassDesc& mask = *find(c, "glow/mask");
  CHECK(mask.kind == graph::PassKind::mask);
  CHECK(mask.reads == Names{"scene.depth"});
  CHECK(mask.writes == Names{"glow/stencil"});
  REQUIRE(c.masks.size() == 1);
  CHECK(c.masks[0].pass == "glow/mask");
  CHECK(c.masks[0].mask == "window");
  // The scene renders depth, which the mask is tested against.
  const Names sceneWrites = find(c, "scene")->writes;
  CHECK(std::count(sceneWrites.begin(), sceneWrites.end(), "scene.depth") == 1);
  // The effect still reads its input everywhere; the composite picks per pixel.
  CHECK(find(c, "glow/bright")->reads == Names{"scene.color"});
  const graph::PassDesc& comp = *find(c, "glow/composite");
  CHECK(comp.kind == graph::PassKind::masked);
  CHECK(comp.reads == Names{"scene.color", "glow/combine", "glow/stencil"});
  CHECK(comp.writes == Names{"output"});
  CHECK(comp.mode == "fragment");
  const PassProgram* prog = c.findProgram("glow/composite");
  REQUIRE(prog);
  REQUIRE(prog->samplers.size() == 2);
  CHECK(prog->samplers[0].sampler == std::string(kMaskedPrevious));
  CHECK(prog->samplers[1].resource == "glow/combine");
}

TEST_CASE("chain mask: an unknown mask name is an error at the entry, with a suggestion") {
  auto out = expandText(R"({"effects": [
    {"effect": "glow", "mask": "windw"}]})",
                        {"circle", "window"});
  REQUIRE_FALSE(out.ok());
  CHECK(out.error().str() ==
        "dir/c.json:2:5: error: unknown mask 'windw'; did you mean 'window'? (the scene's "
        "masks: 'circle', 'window')");
}
