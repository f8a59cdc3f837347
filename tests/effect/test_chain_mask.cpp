// Chain entries with "mask": the mask pass, the effect's passes and the stencil-tested
// composite (engine/effect/chain_mask.h). No GL: tests/scene_gl/test_masks.cpp runs them.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/chain_mask.h"
#include "engine/graph/plan.h"
#include "tests/effect/effect_test_util.h"
#include "tests/expanded_lookup.h"

using namespace fx;
using namespace fx::effect;

namespace {

using Names = std::vector<std::string>;

Result<ExpandedChain> expandWithMasks(const std::string& text, const Names& masks) {
  ExpandOptions options;
  options.scenePass = true;
  options.masks = masks;
  return loadAndExpandChain(ChainSource::text(text, "dir/c.json"),
                            effect::test::fixtureSearchPath(), options);
}

const graph::PassDesc* find(const ExpandedChain& c, const std::string& name) {
  for (const graph::PassDesc& p : c.graph.passes)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

TEST_CASE("chain mask: a masked entry adds the mask pass and a stencil-tested composite") {
  auto out = expandWithMasks(R"({"effects": [{"effect": "glow", "mask": "window"}]})",
                             {"circle", "window"});
  REQUIRE(out.ok());
  const ExpandedChain& c = out.value();
  Names names;
  for (const graph::PassDesc& p : c.graph.passes) names.push_back(p.name);
  CHECK(names == Names{"scene", "masks", "glow/bright", "glow/combine", "glow/composite"});
  const graph::PassDesc& mask = *find(c, "masks");
  CHECK(mask.kind == graph::PassKind::mask);
  CHECK(mask.reads == Names{"scene.depth"});
  CHECK(mask.writes == Names{"masks/stencil"});
  CHECK(mask.modeReason == "rasterises 'window' = 1 into the stencil");
  CHECK(c.stencilMasks == Names{"window"});
  // The scene renders depth, which the mask is tested against.
  const Names sceneWrites = find(c, "scene")->writes;
  CHECK(std::count(sceneWrites.begin(), sceneWrites.end(), "scene.depth") == 1);
  // The effect still reads its input everywhere; the composite picks per pixel.
  CHECK(find(c, "glow/bright")->reads == Names{"scene.color"});
  const graph::PassDesc& comp = *find(c, "glow/composite");
  CHECK(comp.kind == graph::PassKind::masked);
  CHECK(comp.reads == Names{"scene.color", "glow/combine", "masks/stencil"});
  CHECK(comp.writes == Names{"output"});
  CHECK(comp.mode == graph::PassMode::fragment);
  const PassProgram* prog = fx::test::findProgram(c, "glow/composite");
  REQUIRE(prog);
  REQUIRE(prog->samplers.size() == 2);
  CHECK(prog->samplers[0].sampler == std::string(kMaskedPrevious));
  CHECK(prog->samplers[1].resource == "glow/combine");
  // The region: the effect's passes grown by its footprint (1 + 6 * sigma 2), then the composite.
  REQUIRE(c.regions.size() == 1);
  const ExpandedChain::Region& r = c.regions[0];
  CHECK(r.mask == "window");
  CHECK(r.stencil == 1);
  CHECK(r.footprint == 13);
  CHECK(fx::test::regionPasses(c, 0) == Names{"glow/bright", "glow/combine"});
  CHECK(fx::test::regionPasses(c, 0, true) == Names{"glow/composite"});
}

TEST_CASE(
    "chain mask: masks share one stencil, a value each, and a repeated mask keeps its value") {
  auto out = expandWithMasks(R"({"effects": [
    {"effect": "glow", "mask": "window"},
    {"effect": "glow", "mask": "circle", "params": {"sigma": 0.5}},
    {"effect": "glow", "mask": "window"}]})",
                             {"circle", "window"});
  REQUIRE(out.ok());
  const ExpandedChain& c = out.value();
  CHECK(c.stencilMasks == Names{"window", "circle"});
  CHECK(find(c, "masks")->modeReason == "rasterises 'window' = 1, 'circle' = 2 into the stencil");
  REQUIRE(c.regions.size() == 3);
  CHECK(c.regions[0].stencil == 1);
  CHECK(c.regions[1].stencil == 2);
  CHECK(c.regions[1].footprint == 4);
  CHECK(c.regions[2].stencil == 1);
  CHECK(fx::test::regionPasses(c, 2) == Names{"glow#3/bright", "glow#3/combine"});
  int maskPasses = 0;
  for (const graph::PassDesc& p : c.graph.passes) maskPasses += p.kind == graph::PassKind::mask;
  CHECK(maskPasses == 1);
  // The first composite's previous value is the import scene.color, so it copies into
  // glow/masked; the second updates glow/masked in place; the last writes the output.
  CHECK(find(c, "glow/composite")->writes == Names{"glow/masked"});
  CHECK(find(c, "glow#2/composite")->reads == Names{"glow#2/combine", "masks/stencil"});
  CHECK(find(c, "glow#2/composite")->modifies == Names{"glow/masked"});
  CHECK(find(c, "glow#2/composite")->writes.empty());
  CHECK(find(c, "glow#3/composite")->reads ==
        Names{"glow/masked", "glow#3/combine", "masks/stencil"});
  CHECK(find(c, "glow#3/composite")->writes == Names{"output"});
}

TEST_CASE("chain mask: a composite modifies the previous value in place where that is safe") {
  auto out = expandWithMasks(R"({"effects": [
    {"effect": "glow"},
    {"effect": "glow", "mask": "window"},
    {"effect": "glow", "area": {"center": [1, 2, 3], "size": 0.5}},
    {"effect": "glow"}]})",
                             {"window"});
  REQUIRE(out.ok());
  const ExpandedChain& c = out.value();
  // The previous value of both composites is glow/combine, an rgba16f intermediate of the
  // viewport's size: each composite makes its next version and reads only the effect's result
  // (and the stencil); no INSTANCE/masked resource exists.
  const graph::PassDesc& masked = *find(c, "glow#2/composite");
  CHECK(masked.modifies == Names{"glow/combine"});
  CHECK(masked.reads == Names{"glow#2/combine", "masks/stencil"});
  CHECK(masked.writes.empty());
  const graph::PassDesc& area = *find(c, "glow#3/composite");
  CHECK(area.modifies == Names{"glow/combine"});
  CHECK(area.reads == Names{"glow#3/combine"});
  for (const graph::ResourceDesc& r : c.graph.resources)
    CHECK(r.name.find("/masked") == std::string::npos);
  // The effects after a composite read the version it made; the program draws the result
  // alone.
  CHECK(find(c, "glow#3/bright")->reads == Names{"glow/combine"});
  CHECK(find(c, "glow#4/bright")->reads == Names{"glow/combine"});
  const PassProgram* prog = fx::test::findProgram(c, "glow#2/composite");
  REQUIRE(prog);
  CHECK(prog->output == "glow/combine");
  REQUIRE(prog->samplers.size() == 1);
  CHECK(prog->samplers[0].sampler == std::string(kMaskedResult));
  CHECK(prog->samplers[0].resource == "glow#2/combine");

  // Compiled: one resource with three versions, the effect's passes before the composite that
  // overwrites what they read.
  auto plan = graph::compile(c.graph, {64, 64});
  REQUIRE(plan.ok());
  const int r = plan->findResource("glow/combine");
  REQUIRE(r >= 0);
  CHECK(plan->resources[size_t(r)].versions.size() == 3);
  CHECK(plan->findPass("glow#2/bright") < plan->findPass("glow#2/composite"));
  CHECK(plan->findPass("glow#2/combine") < plan->findPass("glow#2/composite"));
  CHECK(plan->findPass("glow#2/composite") < plan->findPass("glow#3/bright"));
}

TEST_CASE("chain mask: an import, another size or format, or the last entry composite by copy") {
  // The first entry's previous value is the import scene.color: its contents may be the
  // caller's input image, read again next frame.
  graph::Graph g;
  graph::ResourceDesc half;
  half.name = "half";
  half.size.scaleX = half.size.scaleY = 0.5;
  graph::ResourceDesc eight;
  eight.name = "eight";
  eight.format = graph::Format::rgba8;
  graph::ResourceDesc hist;
  hist.name = "hist";
  hist.history = true;
  graph::ResourceDesc full;
  full.name = "full";
  g.resources = {*graph::importedDefault(graph::kSceneColor), half, eight, hist, full};
  CHECK_FALSE(compositeInPlace(g, graph::kSceneColor, graph::Format::rgba16f));
  CHECK_FALSE(compositeInPlace(g, "half", graph::Format::rgba16f));
  CHECK_FALSE(compositeInPlace(g, "eight", graph::Format::rgba16f));
  CHECK_FALSE(compositeInPlace(g, "hist", graph::Format::rgba16f));
  CHECK_FALSE(compositeInPlace(g, "full", graph::Format::rgba32f));
  CHECK_FALSE(compositeInPlace(g, "missing", graph::Format::rgba16f));
  CHECK(compositeInPlace(g, "full", graph::Format::rgba16f));

  // The last entry, masked after an intermediate: its composite writes the output, not in place.
  auto out = expandWithMasks(
      R"({"effects": [{"effect": "glow"}, {"effect": "glow", "mask": "w"}]})", {"w"});
  REQUIRE(out.ok());
  const graph::PassDesc& comp = *find(out.value(), "glow#2/composite");
  CHECK(comp.modifies.empty());
  CHECK(comp.writes == Names{"output"});
  CHECK(comp.reads == Names{"glow/combine", "glow#2/combine", "masks/stencil"});
}

TEST_CASE("chain mask: an area entry has a composite and no mask pass") {
  auto out = expandWithMasks(R"({"effects": [
    {"effect": "glow", "area": {"center": [1, 2, 3], "size": 0.5}}]})",
                             {});
  REQUIRE(out.ok());
  const ExpandedChain& c = out.value();
  CHECK_FALSE(find(c, "masks"));
  REQUIRE(c.regions.size() == 1);
  const ExpandedChain::Region& r = c.regions[0];
  REQUIRE(r.area);
  CHECK(r.area->center == std::array<float, 3>{1, 2, 3});
  CHECK(r.area->size == std::array<float, 3>{0.5f, 0.5f, 0.5f});
  CHECK(r.stencil == 0);
  CHECK(find(c, "glow/composite")->reads == Names{"scene.color", "glow/combine"});
}

TEST_CASE("chain mask: an effect without a footprint is unbounded") {
  auto out = expandWithMasks(R"({"effects": [{"effect": "trail", "mask": "window"}]})", {"window"});
  REQUIRE(out.ok());
  REQUIRE(out->regions.size() == 1);
  CHECK(out->regions[0].footprint == -1);
}

TEST_CASE("chain mask: masks declared in the chain, triangulated, hide scene masks") {
  auto out = expandWithMasks(R"({
    "masks": {"window": {"polygons": [[[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0],
                                       [0, 2, 0]]]},
              "quad": {"polygons": [[[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]]}},
    "effects": [{"effect": "glow", "mask": "quad"}, {"effect": "glow", "mask": "window"}]})",
                             {"window"});
  REQUIRE(out.ok());
  REQUIRE(out->chainMasks.size() == 2);
  // An L of 6 corners is 4 triangles, a quad 2.
  CHECK(out->chainMasks[0].name == "window");
  CHECK(out->chainMasks[0].triangles.size() == 4 * 9);
  CHECK(out->chainMasks[1].triangles.size() == 2 * 9);
  CHECK(out->stencilMasks == Names{"quad", "window"});
}

TEST_CASE("chain mask: an unknown mask name is an error at the mask, with a suggestion") {
  auto out = expandWithMasks(R"({"effects": [
    {"effect": "glow", "mask": "windw"}]})",
                             {"circle", "window"});
  REQUIRE_FALSE(out.ok());
  CHECK(out.error().str() ==
        "dir/c.json:2:32: error: unknown mask 'windw'; did you mean 'window'? (the masks: "
        "'circle', 'window')");
}

TEST_CASE("chain mask: a pass of an absolute size is not bounded") {
  auto out =
      expandWithMasks(R"({"effects": [{"effect": "feedback", "mask": "window"}]})", {"window"});
  REQUIRE(out.ok());
  REQUIRE(out->regions.size() == 1);
  // feedback/stats is 16x1: a statistic, not an image of the screen.
  CHECK(fx::test::regionPasses(out.value(), 0) == Names{"feedback/accumulate", "feedback/resolve"});
}
