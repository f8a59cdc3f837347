// glTF fields and budgets of engine/core/limits.h (docs/reliability.md): index fields that are
// negative, fractional or beyond int32, a minVersion above 2.0, a negative byteOffset, and
// accessors that claim more numbers than the file could hold, each an error at its value.
#include "engine/scene/gltf_internal.h"
#include "tests/error_id_lists.h"
#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

TEST_CASE("gltf limits: index fields must be integers from 0 to 2^31 - 1") {
  // -2 indexed materials out of bounds at render; 2147483648 wrapped to a negative int;
  // 4294967296 wrapped to 0; 1.5 and 1e10 were taken as some other index.
  const char* bad[] = {"-2", "2147483648", "1.5", "1e10", "4294967296"};
  for (const char* value : bad) {
    CAPTURE(value);
    const std::string path = triangleWith("index.gltf", [&](nlohmann::json& g) {
      g["meshes"][0]["primitives"][0]["material"] = nlohmann::json::parse(value);
      // json::array: a braced list of one element is an array for GCC but the element itself
      // for clang (nlohmann's initializer-list rule), and the schema check refuses an object.
      g["materials"] = nlohmann::json::array({nlohmann::json::object()});
    });
    CHECK(idsOf(path) ==
          Lines{loc(path, "/meshes/0/primitives/0/material") + ": gltf_index_invalid"});
  }
  const std::string node = triangleWith("node_index.gltf", [](nlohmann::json& g) {
    g["scenes"][0]["nodes"] = {-1};
    g["nodes"][0]["children"] = {0.5};
  });
  CHECK(idsOf(node) == Lines{loc(node, "/nodes/0/children/0") + ": gltf_index_invalid",
                             loc(node, "/scenes/0/nodes/0") + ": gltf_index_invalid"});
  const std::string attr = triangleWith("attribute_index.gltf", [](nlohmann::json& g) {
    g["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 4294967296.0;
  });
  CHECK(idsOf(attr) ==
        Lines{loc(attr, "/meshes/0/primitives/0/attributes/POSITION") + ": gltf_index_invalid"});
  // extras belong to the application and are not checked.
  const std::string extras = triangleWith("extras_index.gltf", [](nlohmann::json& g) {
    g["nodes"][0]["extras"] = {{"mesh", -7}};
  });
  CHECK(loadGltf(extras).ok());
}

TEST_CASE("gltf limits: a negative accessor byteOffset is an error") {
  const std::string path = triangleWith(
      "negative_offset.gltf", [](nlohmann::json& g) { g["accessors"][0]["byteOffset"] = -12; });
  CHECK(idsOf(path) == Lines{loc(path, "/accessors/0/byteOffset") + ": gltf_index_invalid"});
}

TEST_CASE("gltf limits: an asset minVersion above 2.0 is refused") {
  const std::string path =
      triangleWith("min_version.gltf", [](nlohmann::json& g) { g["asset"]["minVersion"] = "2.5"; });
  CHECK(idsOf(path) == Lines{loc(path, "/asset/minVersion") + ": gltf_min_version"});
  const std::string ok = triangleWith("min_version_ok.gltf",
                                      [](nlohmann::json& g) { g["asset"]["minVersion"] = "2.0"; });
  CHECK(loadGltf(ok).ok());
}

TEST_CASE("gltf limits: accessors are held to budgets before anything is read") {
  // Count 2^26 with no bufferView: zeros the spec allows, which took 24 s and 2.5 GB to plan.
  const std::string zeros = triangleWith("zeros.gltf", [](nlohmann::json& g) {
    g["accessors"][0].erase("bufferView");
    g["accessors"][0]["count"] = 1 << 26;
  });
  CHECK(idsOf(zeros) == Lines{loc(zeros, "/accessors/0/count") + ": gltf_accessor_budget"});
  // Within the per-accessor limit, still far more zeros than the file has bytes.
  const std::string strip = triangleWith("zeros_strip.gltf", [](nlohmann::json& g) {
    g["accessors"][0].erase("bufferView");
    g["accessors"][0]["count"] = 1 << 22;
    g["meshes"][0]["primitives"][0]["mode"] = 5;  // TRIANGLE_STRIP
  });
  CHECK(idsOf(strip) == Lines{loc(strip, "/accessors/0/count") + ": gltf_accessor_budget"});
  // A few zeros are fine: the triangle collapses to a point but loads.
  const std::string few = triangleWith(
      "few_zeros.gltf", [](nlohmann::json& g) { g["accessors"][0].erase("bufferView"); });
  CHECK(loadGltf(few).ok());
}
