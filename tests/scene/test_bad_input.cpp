// Bad and hostile files: each gives one clear error naming the file (with line:col where a JSON
// value is at fault), never a crash, and no URI reaches outside the asset's folder.
#include <filesystem>

#include "engine/scene/gltf_internal.h"
#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

namespace {

// The test's asset folder, with a real file just outside it that no URI may reach.
std::string assetDir() {
  const std::string dir = scratchDir("bad/asset");
  writeFile(scratchDir("bad") + "/outside.bin", std::string(36, '\0'));
  return std::filesystem::weakly_canonical(dir).string();
}

std::vector<std::string> errorsOf(const std::string& path) {
  auto r = loadGltf(path);
  return errorStrings(r);
}

// The triangle file with buffer 0 replaced by an external one at `uri`.
std::string withBufferUri(const std::string& name, const std::string& uri) {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  b.finish(g);
  g["buffers"][0]["uri"] = uri;
  return writeFile(assetDir() + "/" + name, g.dump(1));
}

// The triangle file plus image 0 at `uri`, used by a base-colour texture.
std::string withImageUri(const std::string& name, const std::string& uri) {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  b.finish(g);
  g["images"] = {{{"uri", uri}}};
  g["textures"] = {{{"source", 0}}};
  return writeFile(assetDir() + "/" + name, g.dump(1));
}

// "file:line:col" of the JSON value at `pointer` in a written file.
std::string loc(const std::string& path, const std::string& pointer) {
  auto doc = json::Document::parse(readFile(path), path);
  REQUIRE(doc.ok());
  const SourceLoc l = doc->loc(pointer);
  return path + ":" + std::to_string(l.line) + ":" + std::to_string(l.col);
}

}  // namespace

TEST_CASE("bad input: a truncated .glb") {
  if (!haveSamples()) return;
  const std::string path = assetDir() + "/truncated.glb";
  writeFile(path, readFile(samplesDir() + "/Fox/Fox.glb").substr(0, 1000));
  CHECK(errorsOf(path) ==
        std::vector<std::string>{path + ": error: truncated GLB: the header says 162852 bytes but "
                                        "the file has 1000"});
  writeFile(path, "glTF\x02");
  CHECK(errorsOf(path) ==
        std::vector<std::string>{path + ": error: truncated GLB: 5 bytes, less than the 12-byte "
                                        "header"});
}

TEST_CASE("bad input: a truncated .gltf and malformed JSON") {
  if (!haveSamples()) return;
  const std::string box = readFile(samplesDir() + "/Box/Box.gltf");
  const std::string path = writeFile(assetDir() + "/truncated.gltf", box.substr(0, 300));
  CHECK(errorsOf(path) ==
        std::vector<std::string>{path + ":19:17: error: invalid string: missing closing quote"});
  const std::string bad =
      writeFile(assetDir() + "/malformed.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n}\n");
  CHECK(errorsOf(bad) == std::vector<std::string>{
                             bad + ":3:1: error: unexpected '}'; expected a key in double quotes "
                                   "(JSON does not allow a trailing comma)"});
  const std::string empty = writeFile(assetDir() + "/empty.gltf", "");
  CHECK(errorsOf(empty) ==
        std::vector<std::string>{empty + ":1:1: error: unexpected end of input; expected a value"});
  const std::string text = writeFile(assetDir() + "/text.glb", "{\"asset\": {}}");
  CHECK(errorsOf(text) ==
        std::vector<std::string>{text + ": error: not a GLB file: it does not start with 'glTF'"});
  CHECK(errorsOf(assetDir() + "/nothing.gltf") ==
        std::vector<std::string>{assetDir() +
                                 "/nothing.gltf: error: cannot open file: No such file or "
                                 "directory"});
}

TEST_CASE("bad input: a missing buffer or image file") {
  const std::string buffer = withBufferUri("missing_buffer.gltf", "missing.bin");
  CHECK(errorsOf(buffer) ==
        std::vector<std::string>{loc(buffer, "/buffers/0/uri") +
                                 ": error: buffer 0's file 'missing.bin' does not exist in " +
                                 assetDir()});
  const std::string image = withImageUri("missing_image.gltf", "missing.png");
  CHECK(errorsOf(image) ==
        std::vector<std::string>{loc(image, "/images/0/uri") +
                                 ": error: image 0's file 'missing.png' does not exist in " +
                                 assetDir()});
}

TEST_CASE("bad input: URIs that escape the asset's folder are refused") {
  struct Case {
    const char* uri;
    const char* problem;
  };
  const Case cases[] = {
      {"../../etc/passwd", "leaves the asset's folder"},
      {"../outside.bin", "leaves the asset's folder"},  // exists: refused anyway
      {"%2e%2e/outside.bin", "leaves the asset's folder"},
      {"sub/../../outside.bin", "leaves the asset's folder"},
      {"/etc/passwd", "is an absolute path; URIs must be relative to the asset's folder"},
      {"file:///etc/passwd",
       "uses the scheme 'file:'; only relative paths and data: URIs are allowed"},
      {"http://example.com/x.bin",
       "uses the scheme 'http:'; only relative paths and data: URIs are allowed"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.uri);
    const std::string buffer = withBufferUri("escape.gltf", c.uri);
    CHECK(errorsOf(buffer) ==
          std::vector<std::string>{loc(buffer, "/buffers/0/uri") + ": error: buffer 0's uri '" +
                                   c.uri + "' " + c.problem});
    const std::string image = withImageUri("escape_image.gltf", c.uri);
    CHECK(errorsOf(image) ==
          std::vector<std::string>{loc(image, "/images/0/uri") + ": error: image 0's uri '" +
                                   c.uri + "' " + c.problem});
  }
}

TEST_CASE("bad input: a symlink inside the folder that points out of it") {
  const std::string link = assetDir() + "/link.bin";
  std::error_code ec;
  std::filesystem::remove(link, ec);
  std::filesystem::create_symlink(scratchDir("bad") + "/outside.bin", link, ec);
  if (ec) {
    MESSAGE("skipped: cannot create a symlink: " << ec.message());
    return;
  }
  const std::string path = withBufferUri("symlink.gltf", "link.bin");
  CHECK(errorsOf(path) ==
        std::vector<std::string>{loc(path, "/buffers/0/uri") +
                                 ": error: buffer 0's uri 'link.bin' leaves the asset's folder"});
}

TEST_CASE("bad input: tinygltf's file callbacks open nothing outside the folder") {
  const std::string root = assetDir();
  const tinygltf::FsCallbacks fs = detail::confinedFs(&root);
  writeFile(root + "/inside.bin", "1234");
  std::vector<unsigned char> out;
  std::string err;
  CHECK(fs.FileExists(root + "/inside.bin", fs.user_data));
  CHECK(fs.ReadWholeFile(&out, &err, root + "/inside.bin", fs.user_data));
  CHECK(out.size() == 4);
  // tinygltf also tries "./uri" (the working directory) and would expand "~" with wordexp.
  CHECK_FALSE(fs.FileExists("./CMakeLists.txt", fs.user_data));
  CHECK_FALSE(fs.FileExists("/etc/passwd", fs.user_data));
  CHECK_FALSE(fs.FileExists(root + "/../outside.bin", fs.user_data));
  CHECK_FALSE(fs.ReadWholeFile(&out, &err, "/etc/passwd", fs.user_data));
  CHECK_FALSE(fs.ReadWholeFile(&out, &err, root + "/../outside.bin", fs.user_data));
  CHECK(fs.ExpandFilePath("~/$(touch x)", fs.user_data) == "~/$(touch x)");
  CHECK_FALSE(fs.WriteWholeFile(&err, root + "/w.bin", {1}, fs.user_data));
}

TEST_CASE("bad input: an unsupported required extension") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  g["extensionsUsed"] = {"KHR_lights_punctual", "KHR_draco_mesh_compression"};
  g["extensionsRequired"] = {"KHR_lights_punctual", "KHR_draco_mesh_compression"};
  const std::string path = writeGltf(assetDir(), "draco.gltf", g, b);
  CHECK(errorsOf(path) ==
        std::vector<std::string>{
            loc(path, "/extensionsRequired/1") +
            ": error: required extension 'KHR_draco_mesh_compression' is not supported "
            "(supported: 'KHR_lights_punctual', 'KHR_materials_emissive_strength', "
            "'KHR_texture_transform', 'KHR_mesh_quantization')"});
  // Used but not required: a warning, and the file loads.
  g["extensionsRequired"] = {"KHR_lights_punctual"};
  auto r = loadGltf(writeGltf(assetDir(), "draco_used.gltf", g, b));
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  CHECK(r->warnings ==
        std::vector<std::string>{
            assetDir() + "/draco_used.gltf: warning: extension 'KHR_draco_mesh_compression' is "
                         "not supported and is ignored"});
}

TEST_CASE("bad input: absurd counts and out-of-range references") {
  BufferBuilder b;
  const nlohmann::json base = triangleGltf(b);
  struct Case {
    const char* name;
    void (*edit)(nlohmann::json&);
    const char* pointer;  // where the error points
    const char* message;
  };
  const Case cases[] = {
      {"count_huge", [](nlohmann::json& g) { g["accessors"][0]["count"] = 4000000000u; },
       "/accessors/0/count",
       "'count' of accessor 0 must be between 1 and 67108864, got 4000000000"},
      {"count_past_view", [](nlohmann::json& g) { g["accessors"][0]["count"] = 1000; },
       "/accessors/0",
       "mesh 0 primitive 0 POSITION needs 12000 bytes of bufferView 0, which has 36"},
      {"offset_past_view", [](nlohmann::json& g) { g["accessors"][0]["byteOffset"] = 1u << 31; },
       "/accessors/0",
       "mesh 0 primitive 0 POSITION needs 18446744073709551615 bytes of bufferView 0, which has "
       "36"},
      {"buffer_huge", [](nlohmann::json& g) { g["buffers"][0]["byteLength"] = 1000000000000; },
       "/buffers/0/byteLength",
       "'byteLength' of buffer 0 must be between 1 and 1073741824, got 1000000000000"},
      {"view_past_buffer", [](nlohmann::json& g) { g["bufferViews"][0]["byteLength"] = 4000; },
       "/bufferViews/0", "bufferView 0 ends at byte 4000, past the end of buffer 0 (36 bytes)"},
      {"view_no_buffer", [](nlohmann::json& g) { g["bufferViews"][0]["buffer"] = 2; },
       "/bufferViews/0/buffer", "'buffer' of bufferView 0 must be between 0 and 0, got 2"},
      {"node_cycle",
       [](nlohmann::json& g) {
         g["nodes"] = {{{"children", {1}}}, {{"children", {0}}}};
         g["scenes"][0]["nodes"] = nlohmann::json::array();
       },
       "/nodes/0", "the node hierarchy has a cycle through node 0"},
      {"two_parents",
       [](nlohmann::json& g) {
         g["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
       },
       "/nodes/1/children/0", "node 2 has more than one parent (1 and 0)"},
      {"child_missing", [](nlohmann::json& g) { g["nodes"][0]["children"] = {7}; },
       "/nodes/0/children/0", "node 0's child 7 does not exist"},
      {"mesh_missing", [](nlohmann::json& g) { g["nodes"][0]["mesh"] = 3; }, "/nodes/0/mesh",
       "node 0's mesh 3 does not exist"},
      {"scene_missing", [](nlohmann::json& g) { g["scene"] = 4; }, "/scene",
       "scene 4 does not exist"},
      {"indices_float", [](nlohmann::json& g) { g["meshes"][0]["primitives"][0]["indices"] = 0; },
       "/accessors/0", "mesh 0 primitive 0 indices: accessor 0 must hold unsigned integers"},
      {"material_missing",
       [](nlohmann::json& g) { g["meshes"][0]["primitives"][0]["material"] = 0; },
       "/meshes/0/primitives/0/material", "mesh 0 primitive 0: material 0 does not exist"},
      {"bad_mask",
       [](nlohmann::json& g) {
         g["nodes"][0]["extras"] = {{"fx_mask", 3}};
       },
       "/nodes/0/extras/fx_mask", "extras.fx_mask must be a non-empty string (the mask's name)"},
      {"version_1", [](nlohmann::json& g) { g["asset"]["version"] = "1.0"; }, "/asset/version",
       "glTF version '1.0' is not supported; expected 2.x"},
      {"too_many_nodes",
       [](nlohmann::json& g) {
         g["nodes"] = nlohmann::json::array();
         for (int i = 0; i < 1100000; ++i) g["nodes"].push_back(nlohmann::json::object());
       },
       "/nodes", "'nodes' has 1100000 entries, above the limit of 1048576"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    nlohmann::json g = base;
    BufferBuilder copy = b;
    copy.finish(g);
    c.edit(g);
    const std::string path = writeFile(assetDir() + "/" + c.name + ".gltf", g.dump(1));
    CHECK(errorsOf(path) ==
          std::vector<std::string>{loc(path, c.pointer) + ": error: " + c.message});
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
  CHECK(errorsOf(path) ==
        std::vector<std::string>{loc(path, "/meshes/0/primitives/0/indices") +
                                 ": error: mesh 0 primitive 0 has index 5 but only 3 vertices"});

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
  CHECK(errorsOf(path) ==
        std::vector<std::string>{loc(path, "/animations/0/samplers/0/input") +
                                 ": error: animation 0 sampler 0: key times must increase (key 2 "
                                 "is at 1.000000)"});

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
  CHECK(errorsOf(path) ==
        std::vector<std::string>{loc(path, "/nodes/0") +
                                 ": error: mesh 0 uses joint 3 but skin 0 has 2"});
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
