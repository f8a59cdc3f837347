// The schema precheck (engine/scene/gltf_schema.cpp): members of the wrong JSON type, required
// members that are missing, string values the specification does not allow and indices past the
// end of their array are errors at the value (or the object that lacks it), where tinygltf gave
// messages of its own without a line. The cases are those a mutation run of the default scene
// found (docs/scene.md, "Bad input"). That valid files pass is tests/scene/test_samples.cpp's
// (the ten third-party models) and every test that loads the repository's scenes.
#include "engine/scene/gltf_internal.h"
#include "tests/error_id_lists.h"
#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

namespace {

// An animation of node 0 whose sampler reads accessor 0 twice: enough for the channel checks.
void addAnimation(nlohmann::json& g) {
  g["animations"] = {
      {{"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "scale"}}}}}},
       {"samplers", {{{"input", 0}, {"output", 0}}}}}};
}

}  // namespace

TEST_CASE("gltf schema: a missing required member is an error at its object") {
  const std::string type =
      triangleWith("schema_type.gltf", [](nlohmann::json& g) { g["accessors"][0].erase("type"); });
  CHECK(idsOf(type) == Lines{loc(type, "/accessors/0") + ": json_missing_key"});
  const auto r = loadGltf(type);
  REQUIRE(!r.ok());
  CHECK(r.error().message == "'accessors/0' is missing required key 'type'");

  const std::string input = triangleWith("schema_input.gltf", [](nlohmann::json& g) {
    addAnimation(g);
    g["animations"][0]["samplers"][0].erase("input");
  });
  CHECK(idsOf(input) == Lines{loc(input, "/animations/0/samplers/0") + ": json_missing_key"});
}

TEST_CASE("gltf schema: a member of the wrong type is an error at the value") {
  const std::string type = triangleWith("schema_type_number.gltf",
                                        [](nlohmann::json& g) { g["accessors"][0]["type"] = 3; });
  CHECK(idsOf(type) == Lines{loc(type, "/accessors/0/type") + ": json_type"});
  const std::string output = triangleWith("schema_output.gltf", [](nlohmann::json& g) {
    addAnimation(g);
    g["animations"][0]["samplers"][0]["output"] = "x";
  });
  CHECK(idsOf(output) == Lines{loc(output, "/animations/0/samplers/0/output") + ": json_type"});
  const std::string matrix = triangleWith("schema_matrix.gltf", [](nlohmann::json& g) {
    g["nodes"][0]["translation"] = {0, "1", 0};
  });
  CHECK(idsOf(matrix) == Lines{loc(matrix, "/nodes/0/translation/1") + ": json_type"});
}

TEST_CASE("gltf schema: an index past its array's end names the array and its size") {
  const std::string indices = triangleWith("schema_indices.gltf", [](nlohmann::json& g) {
    g["meshes"][0]["primitives"][0]["indices"] = 99999;
  });
  CHECK(idsOf(indices) ==
        Lines{loc(indices, "/meshes/0/primitives/0/indices") + ": gltf_missing_object"});
  const auto r = loadGltf(indices);
  REQUIRE(!r.ok());
  const size_t accessors = nlohmann::json::parse(readFile(indices))["accessors"].size();
  CHECK(r.error().message == "'meshes/0/primitives/0/indices' is 99999, but the file has " +
                                 std::to_string(accessors) + " accessors (0 to " +
                                 std::to_string(accessors - 1) + ")");
  // A channel's sampler points into its own animation's samplers.
  const std::string channel = triangleWith("schema_channel.gltf", [](nlohmann::json& g) {
    addAnimation(g);
    g["animations"][0]["channels"][0]["sampler"] = 1;
  });
  CHECK(idsOf(channel) ==
        Lines{loc(channel, "/animations/0/channels/0/sampler") + ": gltf_missing_object"});
  const std::string material = triangleWith("schema_material.gltf", [](nlohmann::json& g) {
    g.erase("materials");
    g["meshes"][0]["primitives"][0]["material"] = 0;
  });
  REQUIRE(!loadGltf(material).ok());
  CHECK(loadGltf(material).error().message ==
        "'meshes/0/primitives/0/material' is 0, but the file has no materials");
}

TEST_CASE("gltf schema: strings outside the specification's values are errors at the value") {
  const std::string path = triangleWith("schema_path.gltf", [](nlohmann::json& g) {
    addAnimation(g);
    g["animations"][0]["channels"][0]["target"]["path"] = "";
  });
  CHECK(idsOf(path) ==
        Lines{loc(path, "/animations/0/channels/0/target/path") + ": json_unknown_choice"});
  const std::string alpha = triangleWith("schema_alpha.gltf", [](nlohmann::json& g) {
    g["materials"] = {{{"alphaMode", "opaque"}}};
  });
  CHECK(idsOf(alpha) == Lines{loc(alpha, "/materials/0/alphaMode") + ": json_unknown_choice"});
  REQUIRE(!loadGltf(alpha).ok());
  CHECK(loadGltf(alpha).error().message ==
        "'materials/0/alphaMode' is 'opaque'; the glTF specification allows: OPAQUE MASK BLEND");
}
