// Helpers for the scene tests: the shared sample models, a scratch folder, and a tiny glTF
// writer (JSON + one base64 data-URI buffer) for synthetic files.
#pragma once

#include <doctest/doctest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/json_doc.h"
#include "engine/scene/scene.h"

#include "tests/doctest_string_lists.h"
#include "tests/error_id_lists.h"
#include "tests/gltf_samples.h"

namespace fx::scene::test {

using fx::test::haveSamples;
using fx::test::samplesDir;

inline std::string scratchDir(const std::string& sub = "") {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fxgraph-test-scene-" + std::to_string(getpid())) / sub;
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string writeFile(const std::string& path, const std::string& bytes) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  return path;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v =
        uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < in.size()) {
    uint32_t v = uint32_t(uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) v |= uint32_t(uint8_t(in[i + 1])) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Builds a glTF's binary buffer: append typed arrays, each 4-byte aligned, and get a bufferView.
struct BufferBuilder {
  std::string bytes;
  nlohmann::json views = nlohmann::json::array();

  template <class T>
  int add(const std::vector<T>& values, int stride = 0) {
    while (bytes.size() % 4) bytes += '\0';
    nlohmann::json view = {
        {"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", values.size() * sizeof(T)}};
    if (stride) view["byteStride"] = stride;
    bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    views.push_back(view);
    return int(views.size()) - 1;
  }

  // Writes buffers/bufferViews into `gltf` (a data URI buffer).
  void finish(nlohmann::json& gltf) const {
    gltf["buffers"] = {{{"byteLength", bytes.size()},
                        {"uri", "data:application/octet-stream;base64," + base64(bytes)}}};
    gltf["bufferViews"] = views;
  }
};

using fx::test::errorStrings;
using fx::test::Lines;

inline Result<Scene> loadSample(const std::string& rel, const LoadOptions& o = {}) {
  return loadGltf(samplesDir() + "/" + rel, o);
}

// A sample model that must load: the test stops with the loader's errors otherwise.
inline Scene requireSample(const std::string& rel) {
  auto s = loadSample(rel);
  REQUIRE_MESSAGE(s.ok(), errorText(s));
  return std::move(s).value();
}

inline bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
  return glm::length(a - b) <= eps;
}

inline bool near(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (std::fabs(a[c][r] - b[c][r]) > eps) return false;
  return true;
}

}  // namespace fx::scene::test

namespace fx::scene::test {

// A WxH RGBA PNG (a gradient) as a data URI, written through fx::savePng.
inline std::string pngDataUri(int w, int h) {
  std::vector<uint8_t> px(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < px.size(); ++i) px[i] = uint8_t(i * 37);
  const std::string path = scratchDir() + "/tmp.png";
  REQUIRE(savePng(path, w, h, px.data(), false).ok());
  return "data:image/png;base64," + base64(readFile(path));
}

// A one-triangle glTF skeleton: asset, scene 0 with node 0 carrying mesh 0 (positions from
// `buffer`), ready for a test to modify before writing.
inline nlohmann::json triangleGltf(BufferBuilder& buffer) {
  const std::vector<float> pos = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const int view = buffer.add(pos);
  nlohmann::json g = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
      {"accessors",
       {{{"bufferView", view},
         {"componentType", 5126},
         {"count", 3},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {1, 1, 0}}}}},
  };
  return g;
}

// Writes `gltf` (finishing `buffer` into it) as DIR/NAME and returns the path.
inline std::string writeGltf(const std::string& dir, const std::string& name, nlohmann::json gltf,
                             const BufferBuilder& buffer) {
  buffer.finish(gltf);
  return writeFile(dir + "/" + name, gltf.dump(1));
}

// The bad-input tests' asset folder, with a real file just outside it that no URI may reach.
inline std::string assetDir() {
  const std::string dir = scratchDir("bad/asset");
  writeFile(scratchDir("bad") + "/outside.bin", std::string(36, '\0'));
  return std::filesystem::weakly_canonical(dir).string();
}

// The triangle file with `edit` applied, written as NAME in the bad-input folder.
template <class Edit>
std::string triangleWith(const std::string& name, Edit edit) {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  b.finish(g);
  edit(g);
  return writeFile(assetDir() + "/" + name, g.dump(1));
}

// The errors of loading `path` as "file:line:col: id" (tests/error_id_lists.h).
inline std::vector<std::string> idsOf(const std::string& path) {
  return fx::test::errorIds(loadGltf(path));
}

inline std::vector<std::string> errorsOf(const std::string& path) {
  auto r = loadGltf(path);
  return errorStrings(r);
}

// "file:line:col" of the JSON value at `pointer` in a written file.
inline std::string loc(const std::string& path, const std::string& pointer) {
  auto doc = json::Document::parse(readFile(path), path);
  REQUIRE(doc.ok());
  const SourceLoc l = doc->loc(pointer);
  return path + ":" + std::to_string(l.line) + ":" + std::to_string(l.col);
}

}  // namespace fx::scene::test
