// `filter: mipmap` reads in a chain (engine/effect/chain_annotate.h): pass outputs get `mips`,
// imports a warning.
#include <doctest/doctest.h>

#include "tests/cli_runner.h"
#include "tests/effect/effect_test_util.h"

namespace {

const std::string kEffect = R"({"name": "lod", "passes": [
  {"name": "copy", "shader": "copy.glsl", "inputs": {"src": {"from": "input", "filter": "mipmap"}}},
  {"name": "lod", "shader": "copy.glsl", "inputs": {"src": {"from": "copy", "filter": "mipmap"}}}]})";

}  // namespace

TEST_CASE("chain mips: a pass output read with mipmap gets levels, an import a warning") {
  fx::test::writeScratch("mip_effects/lod/effect.json", kEffect);
  fx::test::writeScratch("mip_effects/lod/copy.glsl",
                         "vec4 effect(vec2 uv, ivec2 p) { return fx_sample_lod(src, uv, 1.0); }\n");
  const std::string chain = fx::test::writeScratch(
      "mip_effects/chain.json",
      R"({"effect_path": ["."], "effects": [{"effect": "lod"}, {"effect": "lod"}]})");
  auto out = fx::effect::loadAndExpandChain(chain, {});
  REQUIRE_MESSAGE(out.ok(), fx::errorText(out));
  // Every pass output that a later pass reads with mipmap: lod#2/copy reads lod/lod, lod's result.
  for (const fx::graph::ResourceDesc& r : out->graph.resources)
    CHECK_MESSAGE(r.mips == (r.name == "lod/copy" || r.name == "lod/lod" || r.name == "lod#2/copy"),
                  r.name);
  // Only the first copy reads an import, scene.color.
  REQUIRE(out->warnings.size() == 1);
  CHECK(out->warnings[0].message ==
        "'scene.color' is an import and has no mip levels; 'src' samples it like 'linear'");
  CHECK(out->warnings[0].loc.line == 2);
}
