// Bad and hostile files: each gives one clear error naming the file (with line:col where a JSON
// value is at fault), never a crash, and no URI reaches outside the asset's folder. Errors are
// asserted by catalogue id and location; a few keep their full message.
#include <filesystem>

#include "engine/scene/gltf_internal.h"
#include "tests/error_id_lists.h"
#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

namespace {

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

}  // namespace

TEST_CASE("bad input: a truncated .glb") {
  if (!haveSamples()) return;
  const std::string path = assetDir() + "/truncated.glb";
  writeFile(path, readFile(samplesDir() + "/Fox/Fox.glb").substr(0, 1000));
  CHECK(errorsOf(path) ==
        std::vector<std::string>{path + ": error: truncated GLB: the header says 162852 bytes but "
                                        "the file has 1000"});
  writeFile(path, "glTF\x02");
  CHECK(idsOf(path) == Lines{path + ": gltf_glb_invalid"});
}

TEST_CASE("bad input: a truncated .gltf and malformed JSON") {
  if (!haveSamples()) return;
  const std::string box = readFile(samplesDir() + "/Box/Box.gltf");
  const std::string path = writeFile(assetDir() + "/truncated.gltf", box.substr(0, 300));
  CHECK(idsOf(path) == Lines{path + ":19:17: json_syntax"});
  const std::string bad =
      writeFile(assetDir() + "/malformed.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n}\n");
  CHECK(errorsOf(bad) == std::vector<std::string>{
                             bad + ":3:1: error: unexpected '}'; expected a key in double quotes "
                                   "(JSON does not allow a trailing comma)"});
  const std::string empty = writeFile(assetDir() + "/empty.gltf", "");
  CHECK(idsOf(empty) == Lines{empty + ":1:1: json_syntax"});
  const std::string text = writeFile(assetDir() + "/text.glb", "{\"asset\": {}}");
  CHECK(idsOf(text) == Lines{text + ": gltf_glb_invalid"});
  CHECK(idsOf(assetDir() + "/nothing.gltf") ==
        Lines{assetDir() + "/nothing.gltf: file_unreadable"});
}

TEST_CASE("bad input: a missing buffer or image file") {
  const std::string buffer = withBufferUri("missing_buffer.gltf", "missing.bin");
  CHECK(errorsOf(buffer) ==
        std::vector<std::string>{loc(buffer, "/buffers/0/uri") +
                                 ": error: buffer 0's file 'missing.bin' does not exist in " +
                                 assetDir()});
  const std::string image = withImageUri("missing_image.gltf", "missing.png");
  CHECK(idsOf(image) == Lines{loc(image, "/images/0/uri") + ": file_not_found"});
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
    CHECK(idsOf(image) == Lines{loc(image, "/images/0/uri") + ": gltf_uri_invalid"});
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
  CHECK(idsOf(path) == Lines{loc(path, "/buffers/0/uri") + ": gltf_uri_invalid"});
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
  CHECK(idsOf(path) == Lines{loc(path, "/extensionsRequired/1") + ": gltf_extension_unsupported"});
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
