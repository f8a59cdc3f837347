// Pointwise fusion at expansion (engine/effect/chain_fuse.h): which passes join, what the fused
// pass and program look like, and why a pass stays alone. No GL: tests/effects/test_fusion.cpp
// renders fused chains against unfused ones.
#include <doctest/doctest.h>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/chain_write.h"
#include "engine/effect/program_structure.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "tests/effect/effect_test_util.h"
#include "tests/expanded_lookup.h"

using namespace fx;
using namespace fx::effect;

namespace {

using Names = std::vector<std::string>;

std::vector<std::string> libraryPath() {
  std::vector<std::string> path = effect::test::fixtureSearchPath();
  path.insert(path.begin(), std::string(FXGRAPH_SOURCE_DIR) + "/effects");
  return path;
}

ExpandedChain expand(const std::string& text, ExpandOptions options = {}) {
  auto out = loadAndExpandChain(ChainSource::text(text, "dir/c.json"), libraryPath(), options);
  REQUIRE_MESSAGE(out.ok(), errorText(out));
  return std::move(out).value();
}

using fx::test::pass;
using fx::test::passNames;

const char* kPointwise5 = R"({"effects": [
  {"effect": "negative", "params": {"amount": 0.5}},
  {"effect": "color_grade", "params": {"contrast": 1.1}},
  {"effect": "negative", "params": {"amount": 0.5}},
  {"effect": "tint_gradient"},
  {"effect": "negative", "params": {"amount": 0.25}}]})";

}  // namespace

TEST_CASE("fusion: five pointwise effects become one pass writing output") {
  const ExpandedChain c = expand(kPointwise5);
  const Names members = {"negative/invert", "color_grade/grade", "negative#2/invert",
                         "tint_gradient/tint", "negative#3/invert"};
  REQUIRE(c.graph.passes.size() == 1);
  const graph::PassDesc& p = c.graph.passes[0];
  CHECK(p.fused == members);
  CHECK(p.name ==
        "negative/invert+color_grade/grade+negative#2/invert+tint_gradient/tint+negative#3/invert");
  CHECK(p.effect == "negative+color_grade+negative#2+tint_gradient+negative#3");
  CHECK(p.reads == Names{"scene.color"});
  CHECK(p.writes == Names{"output"});
  // The intermediates are gone: scene.color and output are the only resources.
  CHECK(c.graph.resources.size() == 2);
  REQUIRE(c.programs.size() == 1);
  // Each member keeps its own parameters, prefixed by its position: the three `amount`s differ.
  const PassProgram& prog = c.programs[0];
  Names uniforms;
  for (const UniformValue& u : prog.uniforms) uniforms.push_back(u.name);
  CHECK(std::find(uniforms.begin(), uniforms.end(), "fx_m0_amount") != uniforms.end());
  CHECK(std::find(uniforms.begin(), uniforms.end(), "fx_m2_amount") != uniforms.end());
  CHECK(std::find(uniforms.begin(), uniforms.end(), "fx_m4_amount") != uniforms.end());
  for (const UniformValue& u : prog.uniforms)
    if (u.name == "fx_m4_amount") CHECK(u.v[0] == 0.25f);
  // The head's input and color_grade's LUT stay samplers; the followers' inputs are the value.
  Names samplers;
  for (const SamplerBinding& b : prog.samplers) samplers.push_back(b.sampler);
  CHECK(samplers == Names{"fx_m0_src", "fx_m1_lut"});

  // The plan shows it: the text's status column and the JSON's `fused` list.
  auto plan = graph::compile(c.graph, {64, 32});
  REQUIRE(plan.ok());
  CHECK(graph::planToText(plan.value()).find("fused 5 passes") != std::string::npos);
  const std::string json = graph::planToJsonText(plan.value());
  CHECK(json.find("\"fused\": [\n        \"negative/invert\",") != std::string::npos);
  CHECK(graph::planToDot(plan.value()).find("\\nfused 5 passes") != std::string::npos);
}

TEST_CASE("fusion: bloom's combine takes grade, tint and tonemap into its store") {
  const ExpandedChain c = expand(R"({"effects": [
    {"effect": "bloom", "params": {"levels": 3}}, {"effect": "color_grade"},
    {"effect": "tint_gradient"}, {"effect": "tonemap"}]})");
  const graph::PassDesc& last = c.graph.passes.back();
  CHECK(last.fused ==
        Names{"bloom/combine", "color_grade/grade", "tint_gradient/tint", "tonemap/tonemap"});
  CHECK(last.writes == Names{"output"});
  // bloom's own passes are not pointwise: extract, 3 down, 3 up, and the fused combine.
  CHECK(c.graph.passes.size() == 8);
}

TEST_CASE("fusion: off with --no-fuse or \"fuse\": false, and each candidate says so") {
  ExpandOptions off;
  off.fuse = false;
  for (const ExpandedChain& c :
       {expand(kPointwise5, off), expand(std::string(R"({"fuse": false, )") + (kPointwise5 + 1))}) {
    CHECK(c.graph.passes.size() == 5);
    CHECK(c.graph.passes[0].fuseNote.empty());  // the first pass has nothing to join
    for (size_t k = 1; k < 5; ++k)
      CHECK(c.graph.passes[k].fuseNote ==
            "not fused: fusion is off (--no-fuse or \"fuse\": false)");
  }
  // The flag is structure: a live reload that turns fusion off prepares again.
  CHECK_FALSE(sameStructure(expand(kPointwise5), expand(kPointwise5, off)));
}

TEST_CASE("fusion: a chain file's \"fuse\" is read and written back") {
  auto doc = json::Document::parse(R"({"fuse": false, "effects": []})", "dir/c.json");
  REQUIRE(doc.ok());
  auto chain = parseChain(doc.value());
  REQUIRE(chain.ok());
  CHECK_FALSE(chain->fuse);
  EffectLibrary none({});
  auto written = chainToJson(chain.value(), "dir/c.json", none);
  REQUIRE(written.ok());
  CHECK(written.value()["fuse"] == false);
  chain->fuse = true;  // the default is not written
  CHECK_FALSE(chainToJson(chain.value(), "dir/c.json", none)->contains("fuse"));
}

TEST_CASE("fusion: barriers (neighbourhood effects, 8-bit results, texture reads, masks)") {
  SUBCASE("a blur between pointwise effects splits the run") {
    const ExpandedChain c = expand(R"({"effects": [{"effect": "negative"},
      {"effect": "box_blur"}, {"effect": "negative"}, {"effect": "tonemap"}]})");
    const graph::PassDesc& last = c.graph.passes.back();
    CHECK(last.fused.size() == 3);
    CHECK(last.fused.front().rfind("box_blur/", 0) == 0);
    CHECK(c.graph.passes.front().name == "negative/invert");
  }
  SUBCASE("an 8-bit intermediate is part of the effect's meaning") {
    const ExpandedChain c =
        expand(R"({"effects": [{"effect": "quantize8"}, {"effect": "negative"}]})");
    CHECK(passNames(c) == Names{"quantize8/round", "negative/invert"});
    CHECK(pass(c, "negative/invert").fuseNote ==
          "not fused: 'quantize8/round' is rgba8, a fixed-point intermediate that is part of the "
          "effect's meaning");
  }
  SUBCASE("a follower that reads its input with texture() stays alone") {
    const ExpandedChain c =
        expand(R"({"effects": [{"effect": "negative"}, {"effect": "direct_read"}]})");
    CHECK(c.graph.passes.size() == 2);
    CHECK(pass(c, "direct_read/scale").fuseNote ==
          "not fused: it reads 'src' with a texture function, not fx_fetch or fx_sample");
  }
  SUBCASE("a masked entry is a barrier on both sides") {
    ExpandOptions masked;
    masked.scenePass = true;
    masked.masks = {"window"};
    const ExpandedChain c = expand(R"({"effects": [{"effect": "negative"},
      {"effect": "tonemap", "mask": "window"}, {"effect": "negative"}]})",
                                   masked);
    for (const graph::PassDesc& p : c.graph.passes) CHECK(p.fused.empty());
    CHECK(pass(c, "tonemap/tonemap").fuseNote ==
          "not fused: a masked or area entry is a fusion barrier");
  }
}

TEST_CASE("fusion: an effect fused with itself keeps its helpers, constants and structs apart") {
  const ExpandedChain c = expand(R"({"effects": [{"effect": "shade", "params": {"amount": 0.25}},
    {"effect": "shade", "params": {"amount": 0.75}}]})");
  REQUIRE(c.programs.size() == 1);
  const std::string& text = c.programs[0].source.text;
  for (const char* define :
       {"#define shade fx_m0_shade", "#define shade fx_m1_shade", "#define kScale fx_m1_kScale",
        "#define Mix fx_m1_Mix", "#define effect fx_m1_effect", "#define src fx_fused_in"})
    CHECK_MESSAGE(text.find(define) != std::string::npos, define);
  // The unguarded luma.glsl is pasted once, by the first member.
  const size_t first = text.find("float luma(");
  REQUIRE(first != std::string::npos);
  CHECK(text.find("float luma(", first + 1) == std::string::npos);
  // Both copies of shade.glsl map back to the same file.
  size_t files = 0;
  for (const std::string& f : c.programs[0].source.files)
    files += f.find("shade.glsl") != std::string::npos;
  CHECK(files == 1);
}
