// Index and count fields of a glTF file, checked on the JSON before tinygltf reads them into
// ints: tinygltf casts whatever number it finds, so -2, 1.5, 1e10 or 2147483648 (which wraps to
// a negative int) would reach the loader as some other index, and a negative material index is
// read out of bounds at render. Every such field must be an integer from 0 to 2^31 - 1.
#include <cmath>

#include "engine/core/json_read.h"
#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

using json::Collector;
using json::Node;

// Members that hold one index, wherever they appear (in any object outside "extras").
const std::string_view kIndexKeys[] = {"accessor", "buffer",   "bufferView", "camera",
                                       "index",    "indices",  "input",      "inverseBindMatrices",
                                       "light",    "material", "mesh",       "node",
                                       "output",   "sampler",  "scene",      "skeleton",
                                       "skin",     "source",   "texCoord"};
// Sizes and offsets: non-negative integers too; their upper bounds are the precheck's and the
// accessor reader's, with their own messages.
const std::string_view kSizeKeys[] = {"byteLength", "byteOffset", "byteStride", "count"};
// Members that hold an array of indices.
const std::string_view kIndexArrayKeys[] = {"children", "joints", "nodes"};

bool isIndexKey(std::string_view key) {
  for (std::string_view k : kIndexKeys)
    if (k == key) return true;
  return false;
}

bool isSizeKey(std::string_view key) {
  for (std::string_view k : kSizeKeys)
    if (k == key) return true;
  return false;
}

bool isIndexArrayKey(std::string_view key) {
  for (std::string_view k : kIndexArrayKeys)
    if (k == key) return true;
  return false;
}

// A JSON number that is an integer in [0, limits::kGltfIndex]; integral floats ("2.0") pass.
bool isIndex(const json::Value& v) {
  if (v.is_number_unsigned()) return v.get<uint64_t>() <= uint64_t(limits::kGltfIndex);
  if (v.is_number_integer()) return v.get<int64_t>() >= 0 && v.get<int64_t>() <= limits::kGltfIndex;
  const double d = v.get<double>();
  return std::floor(d) == d && d >= 0 && d <= double(limits::kGltfIndex);
}

// A size may be above the index range (the range checks say so later); never negative or
// fractional.
bool isSize(const json::Value& v) {
  if (v.is_number_unsigned()) return true;
  if (v.is_number_integer()) return v.get<int64_t>() >= 0;
  const double d = v.get<double>();
  return std::floor(d) == d && d >= 0;
}

void checkNumber(Collector& c, const Node& n, const std::string& name, bool size = false) {
  if (!n.value().is_number() || (size ? isSize(n.value()) : isIndex(n.value()))) return;
  if (size) {
    c.add(n.error(ErrorId::gltf_index_invalid,
                  "'" + name + "' must be a non-negative integer, got " + n.value().dump()));
    return;
  }
  c.add(n.error(ErrorId::gltf_index_invalid, "'" + name + "' must be an integer from 0 to " +
                                                 std::to_string(limits::kGltfIndex) + ", got " +
                                                 n.value().dump()));
}

// Every index of `obj` and below; "extras" are the application's and are left alone. The JSON
// is at most limits::kJsonDepth deep, which bounds the recursion.
void walk(Collector& c, const Node& obj) {
  for (const Node& m : obj.children()) {
    const std::string& key = m.key();
    if (key == "extras") continue;
    if (isIndexKey(key) || isSizeKey(key)) {
      checkNumber(c, m, key, isSizeKey(key));
    } else if (isIndexArrayKey(key) && m.isArray()) {
      for (const Node& e : m.children()) checkNumber(c, e, key);
    } else if (key == "attributes" && m.isObject()) {
      for (const Node& a : m.children()) checkNumber(c, a, a.key());
    } else if (key == "targets" && m.isArray()) {
      for (const Node& t : m.children())
        if (t.isObject())
          for (const Node& a : t.children()) checkNumber(c, a, a.key());
    }
    if (m.isObject()) {
      walk(c, m);
    } else if (m.isArray()) {
      for (const Node& e : m.children())
        if (e.isObject()) walk(c, e);
    }
  }
}

}  // namespace

void checkIndexFields(Collector& c, const Node& root) { walk(c, root); }

}  // namespace fx::scene::detail
