// Bad data inside well-formed files: absurd counts, references out of range, indices, key times
// and joints that don't fit, undecodable or huge images. One clear error each, at the JSON value,
// asserted by its catalogue id; a few keep their full message.
#include "tests/error_id_lists.h"
#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

TEST_CASE("bad input: absurd counts and out-of-range references") {
  BufferBuilder b;
  const nlohmann::json base = triangleGltf(b);
  struct Case {
    const char* name;
    void (*edit)(nlohmann::json&);
    const char* pointer;  // where the error points
    const char* id;
  };
  const Case cases[] = {
      {"count_huge", [](nlohmann::json& g) { g["accessors"][0]["count"] = 4000000000u; },
       "/accessors/0/count", "json_out_of_range"},
      {"count_past_view", [](nlohmann::json& g) { g["accessors"][0]["count"] = 1000; },
       "/accessors/0", "gltf_accessor_bounds"},
      {"offset_past_view", [](nlohmann::json& g) { g["accessors"][0]["byteOffset"] = 1u << 31; },
       "/accessors/0", "gltf_accessor_bounds"},
      {"buffer_huge", [](nlohmann::json& g) { g["buffers"][0]["byteLength"] = 1000000000000; },
       "/buffers/0/byteLength", "json_out_of_range"},
      {"view_past_buffer", [](nlohmann::json& g) { g["bufferViews"][0]["byteLength"] = 4000; },
       "/bufferViews/0", "gltf_view_past_buffer"},
      {"view_no_buffer", [](nlohmann::json& g) { g["bufferViews"][0]["buffer"] = 2; },
       "/bufferViews/0/buffer", "gltf_missing_object"},
      {"node_cycle",
       [](nlohmann::json& g) {
         g["nodes"] = {{{"children", {1}}}, {{"children", {0}}}};
         g["scenes"][0]["nodes"] = nlohmann::json::array();
       },
       "/nodes/0", "gltf_node_invalid"},
      {"two_parents",
       [](nlohmann::json& g) {
         g["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
       },
       "/nodes/1/children/0", "gltf_node_invalid"},
      {"child_missing", [](nlohmann::json& g) { g["nodes"][0]["children"] = {7}; },
       "/nodes/0/children/0", "gltf_missing_object"},
      {"mesh_missing", [](nlohmann::json& g) { g["nodes"][0]["mesh"] = 3; }, "/nodes/0/mesh",
       "gltf_missing_object"},
      {"scene_missing", [](nlohmann::json& g) { g["scene"] = 4; }, "/scene", "gltf_missing_object"},
      {"indices_float", [](nlohmann::json& g) { g["meshes"][0]["primitives"][0]["indices"] = 0; },
       "/accessors/0", "gltf_accessor_invalid"},
      {"material_missing",
       [](nlohmann::json& g) { g["meshes"][0]["primitives"][0]["material"] = 0; },
       "/meshes/0/primitives/0/material", "gltf_missing_object"},
      {"bad_mask",
       [](nlohmann::json& g) {
         g["nodes"][0]["extras"] = {{"fx_mask", 3}};
       },
       "/nodes/0/extras/fx_mask", "gltf_mesh_invalid"},
      {"version_1", [](nlohmann::json& g) { g["asset"]["version"] = "1.0"; }, "/asset/version",
       "gltf_version"},
      {"too_many_nodes",
       [](nlohmann::json& g) {
         g["nodes"] = nlohmann::json::array();
         for (int i = 0; i < 1100000; ++i) g["nodes"].push_back(nlohmann::json::object());
       },
       "/nodes", "gltf_too_many_entries"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    nlohmann::json g = base;
    BufferBuilder copy = b;
    copy.finish(g);
    c.edit(g);
    const std::string path = writeFile(assetDir() + "/" + c.name + ".gltf", g.dump(1));
    CHECK(idsOf(path) == Lines{loc(path, c.pointer) + ": " + c.id});
  }
}

TEST_CASE("bad input: indices, key times and joints that do not fit the data") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  const int idx = b.add(std::vector<uint16_t>{0, 1, 5});
  g["accessors"].push_back(
      {{"bufferView", idx}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
  g["meshes"][0]["primitives"][0]["indices"] = 1;
  std::string path = writeGltf(assetDir(), "index_past.gltf", g, b);
  CHECK(idsOf(path) == Lines{loc(path, "/meshes/0/primitives/0/indices") + ": gltf_mesh_invalid"});

  b = BufferBuilder{};
  g = triangleGltf(b);
  const int times = b.add(std::vector<float>{0, 2, 1});
  const int values = b.add(std::vector<float>{0, 0, 0, 1, 1, 1, 2, 2, 2});
  g["accessors"].push_back(
      {{"bufferView", times}, {"componentType", 5126}, {"count", 3}, {"type", "SCALAR"}});
  g["accessors"].push_back(
      {{"bufferView", values}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  g["animations"] = {
      {{"samplers", {{{"input", 1}, {"output", 2}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "scale"}}}}}}}};
  path = writeGltf(assetDir(), "times.gltf", g, b);
  CHECK(idsOf(path) ==
        Lines{loc(path, "/animations/0/samplers/0/input") + ": gltf_animation_invalid"});

  // JOINTS_0 naming joint 3 of a two-joint skin.
  b = BufferBuilder{};
  g = triangleGltf(b);
  const int joints = b.add(std::vector<uint8_t>{0, 0, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0});
  const int weights = b.add(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
  g["accessors"].push_back(
      {{"bufferView", joints}, {"componentType", 5121}, {"count", 3}, {"type", "VEC4"}});
  g["accessors"].push_back(
      {{"bufferView", weights}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}});
  g["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = 1;
  g["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = 2;
  g["nodes"] = {{{"mesh", 0}, {"skin", 0}}, nlohmann::json::object(), nlohmann::json::object()};
  g["scenes"][0]["nodes"] = {0, 1, 2};
  g["skins"] = {{{"joints", {1, 2}}}};
  path = writeGltf(assetDir(), "joints.gltf", g, b);
  CHECK(idsOf(path) == Lines{loc(path, "/nodes/0") + ": gltf_skin_invalid"});
}

TEST_CASE("bad input: an undecodable image") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  writeFile(assetDir() + "/broken.png", "\x89PNG\r\n\x1a\nnot really");
  g["images"] = {{{"uri", "broken.png"}}};
  const std::string path = writeGltf(assetDir(), "broken_image.gltf", g, b);
  CHECK(errorsOf(path) ==
        std::vector<std::string>{loc(path, "/images/0") +
                                 ": error: image 0 ('broken.png') cannot be decoded: unknown "
                                 "image type"});
}

TEST_CASE("bad input: an image above the size limit is refused before decoding") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  // A PNG header claiming 20000x10: stb_image reads the size from IHDR alone.
  auto be32 = [](uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  writeFile(assetDir() + "/wide.png", std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" +
                                          be32(20000) + be32(10) +
                                          std::string("\x08\x06\0\0\0", 5) + be32(0));
  g["images"] = {{{"uri", "wide.png"}}};
  const std::string path = writeGltf(assetDir(), "wide_image.gltf", g, b);
  CHECK(idsOf(path) == Lines{loc(path, "/images/0") + ": gltf_image_invalid"});
}

TEST_CASE("bad input: a data URI shorter than its byteLength") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  b.finish(g);
  g["buffers"][0]["byteLength"] = 40;
  const std::string path = writeFile(assetDir() + "/short_uri.gltf", g.dump(1));
  CHECK(errorsOf(path) ==
        std::vector<std::string>{loc(path, "/buffers/0/uri") +
                                 ": error: buffer 0's data URI holds 36 bytes but its byteLength "
                                 "is 40"});
  g["buffers"][0]["uri"] = "data:text/plain,hello";
  writeFile(path, g.dump(1));
  CHECK(idsOf(path) == Lines{loc(path, "/buffers/0/uri") + ": gltf_data_uri_invalid"});
}
