// Geometry from synthetic files: component types and normalised ints, byteStride, sparse
// accessors, strips and fans, skipped points, generated normals and tangents, texture transforms.
#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

namespace {

int accessor(nlohmann::json& g, int view, int componentType, int count, const char* type,
             bool normalized = false, int byteOffset = 0) {
  nlohmann::json a = {
      {"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
  if (normalized) a["normalized"] = true;
  if (byteOffset) a["byteOffset"] = byteOffset;
  g["accessors"].push_back(a);
  return int(g["accessors"].size()) - 1;
}

Scene loadJson(const std::string& name, const nlohmann::json& g, const BufferBuilder& b,
               const LoadOptions& o = {}) {
  auto r = loadGltf(writeGltf(scratchDir("geometry"), name, g, b), o);
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  return std::move(r).value();
}

}  // namespace

TEST_CASE("geometry: a non-indexed triangle gets flat normals and generated indices") {
  BufferBuilder b;
  const nlohmann::json g = triangleGltf(b);
  const Scene s = loadJson("flat.gltf", g, b);
  const Primitive& p = s.meshes[0].primitives[0];
  CHECK(p.indices == std::vector<uint32_t>{0, 1, 2});
  CHECK(p.generatedNormals);
  for (const glm::vec3& n : p.normals) CHECK(near(n, glm::vec3(0, 0, 1)));
  CHECK(p.tangents.empty());  // no normal map: no tangents
  CHECK(p.material == -1);
  CHECK(near(p.boundsMax, glm::vec3(1, 1, 0)));
}

TEST_CASE("geometry: quantised and normalised attributes, interleaved by byteStride") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  // Interleaved: SHORT positions (not normalised, KHR_mesh_quantization) then BYTE normalised
  // normals, 8 bytes per vertex.
  struct Vertex {
    int16_t p[3];
    int8_t n[2];  // not read: the stride must step over it
  };
  const std::vector<Vertex> verts = {{{0, 0, 0}, {9, 9}}, {{2, 0, 0}, {9, 9}}, {{0, 3, 0}, {9, 9}}};
  const int interleaved = b.add(verts, 8);
  const std::vector<uint8_t> uv = {0, 255, 255, 255, 0, 0, 0, 0};  // 4 bytes per vec2 + padding
  const std::vector<uint16_t> color = {65535, 0, 32768, 0, 65535, 0, 0, 0, 65535};
  const std::vector<uint8_t> indices = {0, 1, 2};
  g["accessors"] = nlohmann::json::array();
  const int pos = accessor(g, interleaved, 5122, 3, "VEC3");
  accessor(g, b.add(uv), 5121, 3, "VEC2", true);
  accessor(g, b.add(color), 5123, 3, "VEC3", true);
  accessor(g, b.add(indices), 5121, 3, "SCALAR");
  g["meshes"][0]["primitives"][0] = {
      {"attributes", {{"POSITION", pos}, {"TEXCOORD_0", 1}, {"COLOR_0", 2}}}, {"indices", 3}};
  g["extensionsUsed"] = {"KHR_mesh_quantization"};
  g["extensionsRequired"] = {"KHR_mesh_quantization"};
  const Scene s = loadJson("quantized.gltf", g, b, {true, true});
  const Primitive& p = s.meshes[0].primitives[0];
  REQUIRE(p.positions.size() == 3);
  CHECK(p.positions[1] == glm::vec3(2, 0, 0));  // byteStride 8 skips the normals
  CHECK(p.positions[2] == glm::vec3(0, 3, 0));
  CHECK(p.uv0[0] == glm::vec2(0, 1));  // 255 -> 1
  CHECK(p.uv0[1] == glm::vec2(1, 1));
  CHECK(p.colors[0] == glm::vec4(1, 0, 32768.0f / 65535.0f, 1));  // RGB gets alpha 1
  CHECK(p.indices == std::vector<uint32_t>{0, 1, 2});
  CHECK(p.generatedNormals);  // smooth, by option: indices are kept
  CHECK(near(p.normals[0], glm::vec3(0, 0, 1)));
}

TEST_CASE("geometry: BYTE normalised normals clamp -128 to -1") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  const std::vector<int8_t> normals = {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, -128, 0};
  g["accessors"].push_back({{"bufferView", b.add(normals)},
                            {"componentType", 5120},
                            {"count", 3},
                            {"type", "VEC3"},
                            {"normalized", true},
                            {"byteOffset", 0}});
  g["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1;
  // Vertex attributes are 4-byte aligned: a stride of 4 over the 3-byte normals.
  b.views[size_t(1)]["byteStride"] = 4;
  const Scene s = loadJson("bytes.gltf", g, b);
  const Primitive& p = s.meshes[0].primitives[0];
  CHECK_FALSE(p.generatedNormals);
  CHECK(near(p.normals[0], glm::vec3(0, 0, 1)));  // 127 -> 1
  CHECK(near(p.normals[1], glm::vec3(0, 0, 1)));
  CHECK(near(p.normals[2], glm::vec3(0, 0, -1)));  // -128 -> max(-128 / 127, -1) = -1
}

TEST_CASE("geometry: sparse accessors substitute their values") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  const int idx = b.add(std::vector<uint16_t>{2, 0});
  const int val = b.add(std::vector<float>{5, 5, 5});
  g["accessors"][0]["sparse"] = {{"count", 1},
                                 {"indices", {{"bufferView", idx}, {"componentType", 5123}}},
                                 {"values", {{"bufferView", val}}}};
  const Scene s = loadJson("sparse.gltf", g, b);
  const Primitive& p = s.meshes[0].primitives[0];
  CHECK(p.positions[0] == glm::vec3(0, 0, 0));
  CHECK(p.positions[2] == glm::vec3(5, 5, 5));
}

TEST_CASE("geometry: strips and fans become triangle lists, points are skipped") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  const int quad = b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  accessor(g, quad, 5126, 4, "VEC3");
  nlohmann::json prim = {{"attributes", {{"POSITION", 1}}}};
  g["meshes"][0]["primitives"] = {prim, prim, prim};
  g["meshes"][0]["primitives"][0]["mode"] = 5;  // strip
  g["meshes"][0]["primitives"][1]["mode"] = 6;  // fan
  g["meshes"][0]["primitives"][2]["mode"] = 0;  // points
  const Scene s = loadJson("modes.gltf", g, b, {true, true});
  REQUIRE(s.meshes[0].primitives.size() == 2);
  CHECK(s.meshes[0].primitives[0].indices == std::vector<uint32_t>{0, 1, 2, 1, 3, 2});
  CHECK(s.meshes[0].primitives[1].indices == std::vector<uint32_t>{1, 2, 0, 2, 3, 0});
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0].find("mesh 0 primitive 2 draws points or lines; skipped") !=
        std::string::npos);
}

TEST_CASE("geometry: tangents for a normal map follow +u, handedness from the UV winding") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  // A quad facing +z with u along +x and v along -y (glTF's v points down the image).
  const int pos = b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  const int nrm = b.add(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  const int uv = b.add(std::vector<float>{0, 1, 1, 1, 0, 0, 1, 0});
  const int mirrored = b.add(std::vector<float>{1, 1, 0, 1, 1, 0, 0, 0});  // u along -x
  const int idx = b.add(std::vector<uint16_t>{0, 1, 2, 2, 1, 3});
  g["accessors"] = nlohmann::json::array();
  accessor(g, pos, 5126, 4, "VEC3");
  accessor(g, nrm, 5126, 4, "VEC3");
  accessor(g, uv, 5126, 4, "VEC2");
  accessor(g, mirrored, 5126, 4, "VEC2");
  accessor(g, idx, 5123, 6, "SCALAR");
  g["meshes"][0]["primitives"] = {
      {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
       {"indices", 4},
       {"material", 0}},
      {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 3}}},
       {"indices", 4},
       {"material", 0}}};
  // A normal map needs an image: a 1x1 PNG data URI is enough.
  g["images"] = {{{"uri", pngDataUri(1, 1)}}};
  g["textures"] = {{{"source", 0}}};
  nlohmann::json normal = {{"index", 0}};
  normal["extensions"]["KHR_texture_transform"] = {
      {"offset", {0.5, 0}}, {"rotation", 1.5707963}, {"scale", {2, 3}}};
  g["materials"] = nlohmann::json::array({nlohmann::json::object({{"normalTexture", normal}})});
  const Scene s = loadJson("tangents.gltf", g, b);
  const Primitive& p = s.meshes[0].primitives[0];
  CHECK(p.generatedTangents);
  CHECK_FALSE(p.generatedNormals);
  for (const glm::vec4& t : p.tangents) CHECK(near(glm::vec3(t), glm::vec3(1, 0, 0)));
  for (const glm::vec4& t : p.tangents) CHECK(t.w == 1.0f);
  for (const glm::vec4& t : s.meshes[0].primitives[1].tangents) {
    CHECK(near(glm::vec3(t), glm::vec3(-1, 0, 0)));
    CHECK(t.w == -1.0f);  // mirrored UVs flip the bitangent
  }
  CHECK(s.images[0].usedAsData);
  CHECK_FALSE(s.images[0].usedAsColor);
  CHECK(s.images[0].pixels.width == 1);

  // KHR_texture_transform: uv' = T * R * S * uv. (1, 0) scales to (2, 0), rotates by 90 degrees
  // to (0, 2) with the extension's matrix (first column (cos, sin)), then shifts to (0.5, 2).
  const glm::mat3& m = s.materials[0].normalTexture.uvTransform;
  const glm::vec3 uvOut = m * glm::vec3(1, 0, 1);
  CHECK(uvOut.x == doctest::Approx(0.5).epsilon(1e-5));
  CHECK(uvOut.y == doctest::Approx(2.0).epsilon(1e-5));
}
