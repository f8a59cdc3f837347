// When a parameter edit may skip the prepare: effect::sameStructure on real expansions of the
// effect library. Value changes keep the structure (the viewer then only refreshes uniforms);
// repeat counts, textures and which mask or area an entry uses change it (a new prepare).
#include <doctest/doctest.h>

#include <string>

#include "engine/effect/chain_load.h"
#include "engine/effect/program_structure.h"

namespace {

fx::effect::ExpandedChain expand(const std::string& effects, bool masks = false) {
  fx::effect::ExpandOptions options;
  options.scenePass = true;
  if (masks) options.masks = {"window"};
  auto chain = fx::effect::loadAndExpandChain(
      fx::effect::ChainSource::text("{\"effects\": [" + effects + "]}", "structure_chain.json"),
      {std::string(FXGRAPH_SOURCE_DIR) + "/effects"}, options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

const std::string kLuts = std::string(FXGRAPH_SOURCE_DIR) + "/assets/luts/";

std::string bloom(double intensity, int levels) {
  return R"({"effect": "bloom", "params": {"intensity": )" + std::to_string(intensity) +
         R"(, "levels": )" + std::to_string(levels) + "}}";
}
std::string grade(const std::string& lut, const std::string& space) {
  return R"({"effect": "color_grade", "params": {"lut": ")" + kLuts + lut + R"(", "lut_space": ")" +
         space + "\"}}";
}

}  // namespace

TEST_CASE("uniform updates: value edits keep the structure, structural edits do not") {
  const auto base = expand(bloom(0.3, 5) + ", " + grade("warm_33.cube", "srgb"));
  CHECK(fx::effect::sameStructure(base, base));
  CHECK(fx::effect::sameStructure(base,
                                  expand(bloom(0.3, 5) + ", " + grade("warm_33.cube", "srgb"))));

  SUBCASE("a float and an enum value: uniforms only") {
    const auto edited = expand(bloom(0.9, 5) + ", " + grade("warm_33.cube", "linear"));
    CHECK(fx::effect::sameStructure(base, edited));
    bool valueDiffers = false;  // and the new values are there for updateUniforms
    for (size_t p = 0; p < base.programs.size(); ++p)
      for (size_t u = 0; u < base.programs[p].uniforms.size(); ++u)
        for (int k = 0; k < 4; ++k)
          valueDiffers = valueDiffers ||
                         base.programs[p].uniforms[u].v[k] != edited.programs[p].uniforms[u].v[k];
    CHECK(valueDiffers);
  }
  SUBCASE("a repeat count: other passes") {
    CHECK_FALSE(fx::effect::sameStructure(
        base, expand(bloom(0.3, 4) + ", " + grade("warm_33.cube", "srgb"))));
  }
  SUBCASE("a texture parameter: another texture") {
    CHECK_FALSE(fx::effect::sameStructure(
        base, expand(bloom(0.3, 5) + ", " + grade("identity_17.cube", "srgb"))));
  }
  SUBCASE("an entry more, or disabled") {
    CHECK_FALSE(fx::effect::sameStructure(
        base, expand(bloom(0.3, 5) + ", " + grade("warm_33.cube", "srgb") +
                     R"(, {"effect": "negative"})")));
    CHECK_FALSE(fx::effect::sameStructure(
        base, expand(bloom(0.3, 5) + R"(, {"effect": "color_grade", "enabled": false})")));
  }
}

TEST_CASE("uniform updates: masked and area entries keep their structure across value edits") {
  auto blur = [](double sigma, const std::string& where) {
    return R"({"effect": "gaussian_blur", "params": {"sigma": )" + std::to_string(sigma) + "}" +
           (where.empty() ? "" : ", " + where) + "}";
  };
  const std::string window = R"("mask": "window")";
  const auto a = expand(blur(2, window), true);
  CHECK(fx::effect::sameStructure(a, expand(blur(2, window), true)));
  // A new sigma scales the footprint: a value the executor takes without a prepare.
  const auto wider = expand(blur(5, window), true);
  CHECK(fx::effect::sameStructure(a, wider));
  CHECK(wider.regions.at(0).footprint == 25);  // 5 + 4 sigma
  // So is an area's box; a mask instead of an area is not.
  const auto area = expand(blur(2, R"("area": {"center": [0, 1, -3], "size": 1})"), true);
  const auto moved = expand(blur(2, R"("area": {"center": [1, 1, -3], "size": 2})"), true);
  CHECK(fx::effect::sameStructure(area, moved));
  CHECK(moved.regions.at(0).area->center[0] == 1);
  CHECK_FALSE(fx::effect::sameStructure(a, area));
  CHECK_FALSE(fx::effect::sameStructure(a, expand(blur(2, ""), true)));
}
