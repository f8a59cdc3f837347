// Checks on the JSON before tinygltf loads anything, so hostile or broken files fail with the
// line:col of the offending value and nothing outside the asset's folder is ever opened.
// tinygltf itself does not bound bufferView ranges for images, so they are checked here too.
#include <algorithm>
#include <filesystem>

#include "engine/core/error_text.h"
#include "engine/core/json_read.h"
#include "engine/core/names.h"
#include "engine/scene/gltf_internal.h"

namespace fx::scene {

const std::vector<std::string>& supportedExtensions() {
  static const std::vector<std::string> kSupported = {
      "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_texture_transform",
      "KHR_mesh_quantization"};
  return kSupported;
}

}  // namespace fx::scene

namespace fx::scene::detail {

namespace {

using json::Collector;
using json::Node;

const char* const kArrays[] = {"accessors", "animations", "buffers", "bufferViews", "cameras",
                               "images",    "materials",  "meshes",  "nodes",       "samplers",
                               "scenes",    "skins",      "textures"};

// Integer member `key` in [lo, hi]; `fallback` when absent; nullopt (error recorded) when bad.
std::optional<int64_t> intMember(Collector& c, const Node& obj, const char* key, int64_t lo,
                                 int64_t hi, std::optional<int64_t> fallback,
                                 const std::string& what) {
  std::optional<Node> n = obj.find(key);
  if (!n) {
    if (!fallback)
      c.add(obj.error(ErrorId::json_missing_key, what + " is missing required key '" + key + "'"));
    return fallback;
  }
  std::optional<int64_t> v = c.take(json::get<int64_t>(*n));
  if (v && (*v < lo || *v > hi)) {
    c.add(n->error(ErrorId::json_out_of_range, "'" + std::string(key) + "' of " + what +
                                                   " must be between " + std::to_string(lo) +
                                                   " and " + std::to_string(hi) + ", got " +
                                                   std::to_string(*v)));
    return std::nullopt;
  }
  return v;
}

// A buffer's or image's uri: refused if it could reach outside the folder, or if it is missing.
void checkUri(Collector& c, const Context& ctx, const Node& obj, const std::string& what) {
  std::optional<Node> n = obj.find("uri");
  if (!n) return;
  std::optional<std::string> uri = c.take(json::get<std::string>(*n));
  if (!uri) return;
  const UriTarget t = resolveUri(ctx.root, *uri);
  const std::string shown = uri->size() > 80 ? uri->substr(0, 77) + "..." : *uri;
  if (!t.problem.empty()) {
    c.add(n->error(ErrorId::gltf_uri_invalid, what + "'s uri '" + shown + "' " + t.problem));
  } else if (!t.path.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(t.path, ec))
      c.add(n->error(ErrorId::file_not_found,
                     what + "'s file '" + shown + "' does not exist in " + ctx.root));
  }
}

// A buffer's data URI must be base64 and decode to exactly byteLength bytes (tinygltf only
// says "Failed to decode 'uri'", quoting the whole URI).
void checkDataUri(Collector& c, const Node& obj, const std::string& what, int64_t byteLength) {
  std::optional<Node> n = obj.find("uri");
  if (!n || !n->isString()) return;
  const std::string& uri = n->value().get_ref<const std::string&>();
  if (uri.rfind("data:", 0) != 0) return;
  const size_t comma = uri.find(',');
  if (comma == std::string::npos || comma < 7 || uri.compare(comma - 7, 7, ";base64") != 0 ||
      (uri.rfind("data:application/octet-stream;", 0) != 0 &&
       uri.rfind("data:application/gltf-buffer;", 0) != 0)) {
    c.add(n->error(ErrorId::gltf_data_uri_invalid,
                   what + "'s data URI must be 'data:application/octet-stream;base64,' or "
                          "'data:application/gltf-buffer;base64,'"));
    return;
  }
  const size_t payload = uri.size() - comma - 1;
  size_t pad = 0;
  while (pad < 2 && pad < payload && uri[uri.size() - 1 - pad] == '=') ++pad;
  const size_t bytes = payload / 4 * 3 - pad;
  if (payload % 4 != 0)
    c.add(n->error(ErrorId::gltf_data_uri_invalid,
                   what + "'s data URI is not valid base64 (its length is not a multiple of 4)"));
  else if (byteLength > 0 && int64_t(bytes) != byteLength)
    c.add(n->error(ErrorId::gltf_data_uri_invalid,
                   what + "'s data URI holds " + std::to_string(bytes) +
                       " bytes but its byteLength is " + std::to_string(byteLength)));
}

void checkExtensions(Collector& c, const Context& ctx, const Node& root) {
  const std::vector<std::string>& supported = supportedExtensions();
  std::vector<std::string_view> names(supported.begin(), supported.end());
  std::vector<std::string> required;
  if (std::optional<Node> req = root.find("extensionsRequired")) {
    if (!req->isArray()) {
      c.add(json::typeError(*req, "an array of strings"));
    } else {
      for (const Node& e : req->children()) {
        std::optional<std::string> name = c.take(json::get<std::string>(e));
        if (!name) continue;
        required.push_back(*name);
        if (std::find(supported.begin(), supported.end(), *name) == supported.end())
          c.add(e.error(ErrorId::gltf_extension_unsupported,
                        "required extension '" + *name +
                            "' is not supported (supported: " + quotedList(names) + ")"));
      }
    }
  }
  if (std::optional<Node> used = root.find("extensionsUsed"); used && used->isArray()) {
    for (const Node& e : used->children()) {
      if (!e.isString()) continue;
      const std::string name = e.value().get<std::string>();
      if (std::find(supported.begin(), supported.end(), name) == supported.end() &&
          std::find(required.begin(), required.end(), name) == required.end())
        ctx.warn("extension '" + name + "' is not supported and is ignored");
    }
  }
}

void checkAsset(Collector& c, const Node& root) {
  std::optional<Node> asset = root.find("asset");
  if (!asset) {
    c.add(root.error(ErrorId::json_missing_key, "glTF is missing required key 'asset'"));
  } else if (std::optional<Node> v = asset->find("version")) {
    std::optional<std::string> version = c.take(json::get<std::string>(*v));
    if (version && version->rfind("2.", 0) != 0)
      c.add(v->error(ErrorId::gltf_version,
                     "glTF version '" + *version + "' is not supported; expected 2.x"));
  } else {
    c.add(asset->error(ErrorId::json_missing_key, "asset is missing required key 'version'"));
  }
  // glTF 2.0, section 3.2: a loader must refuse an asset whose minVersion it does not support.
  if (!asset) return;
  if (std::optional<Node> mv = asset->find("minVersion")) {
    std::optional<std::string> minVersion = c.take(json::get<std::string>(*mv));
    if (minVersion && *minVersion != "2.0")
      c.add(mv->error(ErrorId::gltf_min_version,
                      "glTF minVersion " + quoteValue(*minVersion) +
                          " is not supported; this loader implements 2.0"));
  }
}

// The top-level arrays the loader reads: arrays of objects, not too long.
void checkArrays(Collector& c, const Node& root) {
  for (const char* key : kArrays) {
    std::optional<Node> a = root.find(key);
    if (!a) continue;
    if (!a->isArray()) {
      c.add(json::typeError(*a, "an array"));
    } else if (a->size() > kMaxArrayEntries) {
      c.add(a->error(ErrorId::gltf_too_many_entries,
                     "'" + std::string(key) + "' has " + std::to_string(a->size()) +
                         " entries, above the limit of " + std::to_string(kMaxArrayEntries)));
    } else {
      for (const Node& e : a->children())
        if (!e.isObject()) c.add(json::typeError(e, "an object"));
    }
  }
}

std::vector<Node> entries(const Node& root, const char* key) {
  std::optional<Node> a = root.find(key);
  return a ? a->children() : std::vector<Node>{};
}

// Buffers: sizes and files. Returns each buffer's byteLength (0 where it is invalid).
std::vector<int64_t> checkBuffers(Collector& c, const Context& ctx, const Node& root) {
  std::vector<int64_t> bufferBytes;
  const std::vector<Node> buffers = entries(root, "buffers");
  for (size_t i = 0; i < buffers.size(); ++i) {
    const std::string what = "buffer " + std::to_string(i);
    bufferBytes.push_back(
        intMember(c, buffers[i], "byteLength", 1, kMaxBufferBytes, std::nullopt, what).value_or(0));
    checkUri(c, ctx, buffers[i], what);
    checkDataUri(c, buffers[i], what, bufferBytes.back());
    if (!buffers[i].find("uri") && !(ctx.binary && i == 0))
      c.add(buffers[i].error(ErrorId::gltf_buffer_no_uri,
                             what + " has no uri (only a GLB's first buffer may omit it)"));
  }
  return bufferBytes;
}

// Buffer views must lie inside their buffers. Returns how many there are.
size_t checkViews(Collector& c, const Node& root, const std::vector<int64_t>& bufferBytes) {
  const std::vector<Node> views = entries(root, "bufferViews");
  for (size_t i = 0; i < views.size(); ++i) {
    const std::string what = "bufferView " + std::to_string(i);
    const auto buffer =
        intMember(c, views[i], "buffer", 0, int64_t(bufferBytes.size()) - 1, std::nullopt, what);
    const auto offset = intMember(c, views[i], "byteOffset", 0, kMaxBufferBytes, 0, what);
    const auto length =
        intMember(c, views[i], "byteLength", 1, kMaxBufferBytes, std::nullopt, what);
    (void)intMember(c, views[i], "byteStride", 4, 252, 4, what);
    if (buffer && offset && length && bufferBytes[size_t(*buffer)] > 0 &&
        *offset + *length > bufferBytes[size_t(*buffer)])
      c.add(views[i].error(ErrorId::gltf_view_past_buffer,
                           what + " ends at byte " + std::to_string(*offset + *length) +
                               ", past the end of buffer " + std::to_string(*buffer) + " (" +
                               std::to_string(bufferBytes[size_t(*buffer)]) + " bytes)"));
  }
  return views.size();
}

// Images: a file inside the folder, a data URI, or a valid bufferView.
void checkImages(Collector& c, const Context& ctx, const Node& root, size_t viewCount) {
  const std::vector<Node> images = entries(root, "images");
  for (size_t i = 0; i < images.size(); ++i) {
    const std::string what = "image " + std::to_string(i);
    checkUri(c, ctx, images[i], what);
    if (images[i].find("bufferView"))
      (void)intMember(c, images[i], "bufferView", 0, int64_t(viewCount) - 1, std::nullopt, what);
    else if (!images[i].find("uri"))
      c.add(images[i].error(ErrorId::gltf_image_no_source,
                            what + " has neither a uri nor a bufferView"));
  }
}

// Numbers per element of an accessor type ("VEC3" is 3); 1 for an unknown type, which the
// reader reports.
size_t typeSize(const Node& accessor) {
  std::optional<Node> t = accessor.find("type");
  if (!t || !t->isString()) return 1;
  const int k = choiceIndex(t->value().get<std::string>(),
                            {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"});
  constexpr size_t kSizes[] = {1, 2, 3, 4, 4, 9, 16};
  return k < 0 ? 1 : kSizes[k];
}

// Accessors: counts against the budgets before anything is read (ranges are checked when read).
// One without a bufferView is all zeros, which the spec allows: its numbers cost memory the file
// never paid for, so they have a budget of their own, the file's byte size in numbers.
void checkAccessors(Collector& c, const Context& ctx, const Node& root, size_t viewCount) {
  const std::vector<Node> accessors = entries(root, "accessors");
  const size_t zeroBudget = std::max(limits::kGltfZeroNumbersMin, ctx.fileBytes);
  size_t total = 0, zeros = 0;
  for (size_t i = 0; i < accessors.size(); ++i) {
    const std::string what = "accessor " + std::to_string(i);
    const std::optional<int64_t> count =
        intMember(c, accessors[i], "count", 1, limits::kGltfIndex, std::nullopt, what);
    if (accessors[i].find("bufferView"))
      (void)intMember(c, accessors[i], "bufferView", 0, int64_t(viewCount) - 1, std::nullopt, what);
    if (!count) continue;
    const size_t numbers = size_t(*count) * typeSize(accessors[i]);
    const bool zeroFilled = !accessors[i].find("bufferView") && !accessors[i].find("sparse");
    const std::optional<Node> countNode = accessors[i].find("count");
    if (size_t(*count) > kMaxAccessorCount) {
      c.add(countNode->error(ErrorId::gltf_accessor_budget, what + " has " +
                                                                std::to_string(*count) +
                                                                " elements, above the limit of " +
                                                                std::to_string(kMaxAccessorCount)));
      continue;
    }
    total += numbers;
    if (zeroFilled) zeros += numbers;
    if (total > kMaxTotalComponents)
      return c.add(countNode->error(ErrorId::gltf_accessor_budget,
                                    "the accessors up to " + what + " hold " +
                                        std::to_string(total) + " numbers, above the budget of " +
                                        std::to_string(kMaxTotalComponents)));
    if (zeroFilled && zeros > zeroBudget)
      return c.add(countNode->error(ErrorId::gltf_accessor_budget,
                                    what + " has no bufferView: its " + std::to_string(numbers) +
                                        " zeros take the accessors without data to " +
                                        std::to_string(zeros) + " numbers, above the budget of " +
                                        std::to_string(zeroBudget) +
                                        " (the file's size in bytes, at least " +
                                        std::to_string(limits::kGltfZeroNumbersMin) + ")"));
  }
}

}  // namespace

Status precheck(const Context& ctx) {
  const Node root = ctx.doc->root();
  if (!root.isObject()) return json::typeError(root, "an object (the glTF root)");
  Collector c;
  checkAsset(c, root);
  checkExtensions(c, ctx, root);
  checkArrays(c, root);
  if (!c.ok()) return c.release();
  checkIndexFields(c, root);
  if (!c.ok()) return c.release();
  checkSchema(c, root);
  if (!c.ok()) return c.release();
  const std::vector<int64_t> bufferBytes = checkBuffers(c, ctx, root);
  const size_t viewCount = checkViews(c, root, bufferBytes);
  checkImages(c, ctx, root, viewCount);
  checkAccessors(c, ctx, root, viewCount);
  if (!c.ok()) return c.release();
  return Ok{};
}

}  // namespace fx::scene::detail
