// A pass may name another effect's shader ("shader": "../gaussian_blur/gaussian.glsl"):
// docs/effect-format.md, "Borrowing another effect's shader". The fixtures are in
// tests/effect/reuse/: `user` borrows `base`'s scale.glsl, which includes a file of base's folder.
#include <algorithm>

#include "engine/core/error_ids.h"
#include "tests/effect/effect_test_util.h"

namespace {

using namespace fx::effect;
using fx::effect::test::testDir;

std::string reuse(const std::string& rel) { return testDir() + "/reuse/" + rel; }

bool listContains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

fx::Result<ExpandedChain> expandOne(const std::string& effect, const std::string& dir) {
  return loadAndExpandChain(
      ChainSource::text(R"({"effects": [{"effect": ")" + effect + R"("}]})", "reuse.json"), {dir});
}

}  // namespace

TEST_CASE("shader reuse: a path into a sibling folder resolves to that file, normalised") {
  auto user = loadEffectFile(reuse("effects/user/effect.json"));
  REQUIRE_MESSAGE(user.ok(), fx::errorText(user));
  REQUIRE(user->passes.size() == 2);
  // "../base/scale.glsl" and "../base/./scale.glsl" name one file, spelled without dots, so hot
  // reload and the program cache see one path.
  CHECK(user->passes[0].shader == reuse("effects/base/scale.glsl"));
  CHECK(user->passes[1].shader == reuse("effects/base/scale.glsl"));
  auto base = loadEffectFile(reuse("effects/base/effect.json"));
  REQUIRE(base.ok());
  CHECK(base->passes[0].shader == user->passes[0].shader);
}

TEST_CASE(
    "shader reuse: the borrowed file's includes resolve from its own folder; all are watched") {
  auto out = expandOne("user", reuse("effects"));
  REQUIRE_MESSAGE(out.ok(), fx::errorText(out));
  REQUIRE(out->programs.size() == 2);
  for (const PassProgram& p : out->programs) {
    CAPTURE(p.pass);
    CHECK(listContains(p.source.files, reuse("effects/base/scale.glsl")));
    CHECK(listContains(p.source.files, reuse("effects/base/scale_helper.glsl")));
    CHECK(p.source.text.find("c.SCALE_CHANNELS *= gain;") != std::string::npos);
    // The borrowing effect's parameters are the uniforms: user's gain (0.5), not base's (2).
    bool gain = false;
    for (const UniformValue& u : p.uniforms)
      if (u.name == "gain") gain = u.v[0] == 0.5f;
    CHECK(gain);
  }
  CHECK(out->programs[1].defines ==
        std::vector<std::pair<std::string, std::string>>{{"SCALE_CHANNELS", "a"}});
  // An edit of base's shader or include reloads a chain that uses only `user`.
  CHECK(listContains(out->files, reuse("effects/base/scale.glsl")));
  CHECK(listContains(out->files, reuse("effects/base/scale_helper.glsl")));
}

TEST_CASE(
    "shader reuse: a missing borrowed shader is an error at the path, saying where it looked") {
  auto e = loadEffectFile(reuse("bad/borrow_missing/effect.json"));
  REQUIRE(!e.ok());
  REQUIRE(e.errors().size() == 1);
  const fx::Error& err = e.errors()[0];
  CHECK(err.id == fx::ErrorId::file_not_found);
  CHECK(err.loc.line == 4);
  CHECK(err.loc.col == 29);
  CHECK(err.message.find("'" + reuse("bad/absent/scale.glsl") + "' not found") !=
        std::string::npos);
  CHECK(err.message.find("resolved from '" + reuse("bad/borrow_missing") + "'") !=
        std::string::npos);
  // A path inside the effect's own folder keeps the short message.
  auto own = loadEffectFile(testDir() + "/bad/missing_shader/effect.json");
  REQUIRE(!own.ok());
  CHECK(own.errors()[0].message.find("resolved from") == std::string::npos);
}

TEST_CASE("shader reuse: sharpen's blur passes are gaussian_blur's shader, not a copy") {
  const std::string fx = std::string(FXGRAPH_SOURCE_DIR) + "/effects";
  auto sharpen = loadEffectFile(fx + "/sharpen/effect.json");
  auto gauss = loadEffectFile(fx + "/gaussian_blur/effect.json");
  REQUIRE_MESSAGE(sharpen.ok(), fx::errorText(sharpen));
  REQUIRE(gauss.ok());
  REQUIRE(sharpen->passes.size() == 3);
  for (int k : {0, 1}) {
    CHECK(sharpen->passes[size_t(k)].shader == gauss->passes[size_t(k)].shader);
    CHECK(sharpen->passes[size_t(k)].defines == gauss->passes[size_t(k)].defines);
  }
  auto out = expandOne("sharpen", fx);
  REQUIRE_MESSAGE(out.ok(), fx::errorText(out));
  CHECK(listContains(out->files, fx + "/gaussian_blur/gaussian.glsl"));
}
