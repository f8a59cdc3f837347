// Shared by the glTF loader's files (not part of the public API): the load context, limits that
// turn absurd files into errors, and each conversion step from tinygltf's model to ours.
#pragma once

#include <tiny_gltf.h>

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/error_ids.h"
#include "engine/core/json_doc.h"
#include "engine/core/json_read.h"
#include "engine/core/limits.h"
#include "engine/scene/scene.h"

namespace fx::scene::detail {

// Limits on what a file may ask for; beyond them it is rejected rather than allocated. They are
// engine/core/limits.h's, named here as the loader's files have always named them.
inline constexpr size_t kMaxArrayEntries = limits::kGltfArrayEntries;
inline constexpr size_t kMaxAccessorCount = limits::kGltfAccessorCount;
inline constexpr size_t kMaxBufferBytes = limits::kGltfBufferBytes;
inline constexpr size_t kMaxImagePixels = limits::kGltfImagePixels;
inline constexpr size_t kMaxTotalComponents = limits::kGltfTotalComponents;
inline constexpr size_t kMaxTotalImagePixels = limits::kGltfTotalImagePixels;

// The file as read: the raw bytes and the JSON text (the whole file, or a GLB's JSON chunk).
struct Source {
  std::vector<unsigned char> bytes;
  std::string jsonText;
  bool binary = false;
};

// Reads the file and, for GLB, checks its header and chunk lengths (truncation shows here).
[[nodiscard]] Result<Source> readSource(const std::string& path);

// Everything a conversion step needs. Errors point into `doc` (line:col of a JSON pointer).
struct Context {
  std::string path;  // as given, for messages
  std::string root;  // the canonical folder every URI must stay inside
  const json::Document* doc = nullptr;
  const tinygltf::Model* model = nullptr;
  LoadOptions options;
  bool binary = false;                // a GLB: buffer 0 may be the BIN chunk
  size_t fileBytes = 0;               // the .gltf or .glb file's size, for budgets
  mutable size_t componentsRead = 0;  // against kMaxTotalComponents
  std::vector<std::string>* warnings = nullptr;

  // An error at the JSON value at `pointer` (the file itself when there is no JSON document).
  [[nodiscard]] Error error(ErrorId id, const std::string& pointer, std::string message) const;
  void warn(std::string message) const;
  // The JSON value at `pointer`, if present.
  [[nodiscard]] std::optional<json::Node> node(const std::string& pointer) const;
};

// "/accessors/3" and friends.
[[nodiscard]] std::string ptr(const char* array, size_t index);

// The position of `s` in `choices`, or -1: glTF's enum strings map onto our enums in order.
[[nodiscard]] inline int choiceIndex(const std::string& s,
                                     std::initializer_list<std::string_view> choices) {
  const auto it = std::find(choices.begin(), choices.end(), s);
  return it == choices.end() ? -1 : int(it - choices.begin());
}

// JSON checks before tinygltf sees the file: version, required extensions, array sizes, buffer
// and image URIs (scheme, absolute, escaping the folder, missing file), bufferView ranges.
[[nodiscard]] Status precheck(const Context& ctx);

// Every index and count field of the JSON (material, mesh, accessor, bufferView, children, ...
// and byteOffset, count) is an integer from 0 to limits::kGltfIndex (gltf_index_invalid).
void checkIndexFields(json::Collector& c, const json::Node& root);
// The members of each object the loader reads: JSON types, required members, string values the
// specification allows, and each index below the length of its array (gltf_schema.cpp).
void checkSchema(json::Collector& c, const json::Node& root);

// A URI's target inside `root`, decoded as tinygltf decodes it; an error message otherwise.
// Returns "" (and no error) for data: URIs.
struct UriTarget {
  std::string path;     // absolute, inside root ("" for data:)
  std::string problem;  // non-empty: why the URI is refused
};
[[nodiscard]] UriTarget resolveUri(const std::string& root, const std::string& uri);

// True when `path` (after resolving "..", "." and symlinks) lies inside `root`.
[[nodiscard]] bool insideRoot(const std::string& root, const std::string& path);

// tinygltf file-system callbacks that only open regular files inside `root` (user_data).
[[nodiscard]] tinygltf::FsCallbacks confinedFs(const std::string* root);

// tinygltf image callback: stb_image, size limits, 8 or 16 bits, always RGBA. `userData` is an
// ImageDecoding, which collects the failures so they can be reported at the image's JSON.
struct ImageDecoding {
  bool decode = true;
  size_t pixels = 0;  // decoded so far, against kMaxTotalImagePixels
  struct Failure {
    int image;
    std::string why;
  };
  std::vector<Failure> failures;
};
bool decodeImage(tinygltf::Image* image, int index, std::string* err, std::string* warn, int, int,
                 const unsigned char* bytes, int size, void* userData);

// Accessor reading, bounds-checked, sparse substitution applied. `where` is the JSON pointer of
// the reference (errors point there) and `what` names it ("mesh 0 primitive 1 POSITION").
struct Floats {
  std::vector<float> v;  // count * components
  int components = 0;
  size_t count = 0;
};
// Every element as floats (normalised ints divided out per the spec); the accessor's type must
// have one of the `allowed` component counts.
[[nodiscard]] Result<Floats> readFloats(const Context& ctx, int accessor,
                                        std::initializer_list<int> allowed,
                                        const std::string& where, const std::string& what);
// Unsigned integer accessors (indices, joints): UNSIGNED_BYTE/SHORT/INT, not normalised.
[[nodiscard]] Result<std::vector<uint32_t>> readUints(const Context& ctx, int accessor,
                                                      int components, const std::string& where,
                                                      const std::string& what);

// extras.fx_mask of the object at `pointer` ("" when absent; an error when not a string).
[[nodiscard]] Result<std::string> readMaskName(const Context& ctx, const std::string& pointer);

// The conversion steps, in load order. Each fills its part of `scene`.
[[nodiscard]] Status convertImages(const Context& ctx, Scene& scene);
[[nodiscard]] Status convertMaterials(const Context& ctx, Scene& scene);
[[nodiscard]] Status convertMeshes(const Context& ctx, Scene& scene);
[[nodiscard]] Status convertNodes(const Context& ctx, Scene& scene);
[[nodiscard]] Status convertCamerasAndLights(const Context& ctx, Scene& scene);
[[nodiscard]] Status convertSkins(const Context& ctx, Scene& scene);
[[nodiscard]] Status convertAnimations(const Context& ctx, Scene& scene);
// Draws, masks, joint-index checks; then bounds and the default camera and light.
[[nodiscard]] Status buildInstances(const Context& ctx, Scene& scene);
void computeBoundsAndDefaults(Scene& scene);

// Generated attributes (mesh_generate.cpp).
void unweld(Primitive& p);  // one vertex per triangle corner, so flat normals can be set
void generateFlatNormals(Primitive& p);
void generateSmoothNormals(Primitive& p);
// Per-triangle UV-gradient tangents accumulated per vertex and Gram-Schmidt orthogonalised;
// returns false (and sets arbitrary perpendiculars) when the primitive has no UVs.
bool generateTangents(Primitive& p, int uvSet);

}  // namespace fx::scene::detail
