// The members of every glTF object the loader reads, checked on the JSON before tinygltf sees
// the file: each member's JSON type, the members the glTF 2.0 schema requires, and every index
// against the length of the array it points into. tinygltf reports these cases in words of its
// own without a line ("'type' property is missing in `Accessor'", "primitive indices accessor
// out of bounds"); here each is an error at the value, or at the object that lacks it.
//
// One table row per member, keyed by the object's schema name, as the glTF 2.0 specification's
// JSON schema lists them (docs/scene.md, "Bad input"). Members the table
// does not name (extensions, extras, the application's own) are left alone.
#include <algorithm>
#include <string_view>

#include "engine/core/error_text.h"
#include "engine/core/json_read.h"
#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

using json::Collector;
using json::Node;

enum class Kind : uint8_t {
  index,        // an index into the top-level array `target` (or a sibling array, see below)
  integer,      // an integer (its range is checked where it is used)
  number,       // any number
  string,       // a string
  boolean,      // true or false
  numbers,      // an array of numbers
  indices,      // an array of indices into `target`
  object,       // an object of schema `target`
  objects,      // an array of objects of schema `target`
  indexObject,  // an object whose every member is an index into `target` (attributes)
  indexObjects  // an array of such objects (morph targets)
};

struct Member {
  std::string_view schema;  // the object it belongs to
  std::string_view key;
  Kind kind;
  bool required;
  // The array an index points into ("accessors", or a path such as
  // "extensions/KHR_lights_punctual/lights"), or the schema of an object member. An index into
  // "^samplers" points into the enclosing animation's own samplers. For a string or an integer:
  // the values the specification allows, separated by '|' ("" for any); for an array of
  // numbers: its length ("" for any).
  std::string_view target;
};

constexpr bool R = true, O = false;

constexpr Member kMembers[] = {
    {"glTF", "scene", Kind::index, O, "scenes"},
    {"glTF", "accessors", Kind::objects, O, "accessor"},
    {"glTF", "animations", Kind::objects, O, "animation"},
    {"glTF", "buffers", Kind::objects, O, "buffer"},
    {"glTF", "bufferViews", Kind::objects, O, "bufferView"},
    {"glTF", "cameras", Kind::objects, O, "camera"},
    {"glTF", "images", Kind::objects, O, "image"},
    {"glTF", "materials", Kind::objects, O, "material"},
    {"glTF", "meshes", Kind::objects, O, "mesh"},
    {"glTF", "nodes", Kind::objects, O, "node"},
    {"glTF", "samplers", Kind::objects, O, "sampler"},
    {"glTF", "scenes", Kind::objects, O, "scene"},
    {"glTF", "skins", Kind::objects, O, "skin"},
    {"glTF", "textures", Kind::objects, O, "texture"},
    {"glTF", "extensions", Kind::object, O, "glTF.extensions"},
    {"glTF.extensions", "KHR_lights_punctual", Kind::object, O, "KHR_lights_punctual"},
    {"KHR_lights_punctual", "lights", Kind::objects, O, "light"},
    {"light", "type", Kind::string, R, "directional|point|spot"},
    {"light", "color", Kind::numbers, O, "3"},
    {"light", "intensity", Kind::number, O, ""},
    {"light", "range", Kind::number, O, ""},
    {"light", "spot", Kind::object, O, "light.spot"},
    {"light.spot", "innerConeAngle", Kind::number, O, ""},
    {"light.spot", "outerConeAngle", Kind::number, O, ""},
    {"accessor", "bufferView", Kind::index, O, "bufferViews"},
    {"accessor", "byteOffset", Kind::integer, O, ""},
    {"accessor", "componentType", Kind::integer, R, "5120|5121|5122|5123|5125|5126"},
    {"accessor", "normalized", Kind::boolean, O, ""},
    {"accessor", "count", Kind::integer, R, ""},
    {"accessor", "type", Kind::string, R, "SCALAR|VEC2|VEC3|VEC4|MAT2|MAT3|MAT4"},
    {"accessor", "max", Kind::numbers, O, ""},
    {"accessor", "min", Kind::numbers, O, ""},
    {"accessor", "sparse", Kind::object, O, "sparse"},
    {"sparse", "count", Kind::integer, R, ""},
    {"sparse", "indices", Kind::object, R, "sparse.indices"},
    {"sparse", "values", Kind::object, R, "sparse.values"},
    {"sparse.indices", "bufferView", Kind::index, R, "bufferViews"},
    {"sparse.indices", "byteOffset", Kind::integer, O, ""},
    {"sparse.indices", "componentType", Kind::integer, R, "5121|5123|5125"},
    {"sparse.values", "bufferView", Kind::index, R, "bufferViews"},
    {"sparse.values", "byteOffset", Kind::integer, O, ""},
    {"animation", "channels", Kind::objects, R, "channel"},
    {"animation", "samplers", Kind::objects, R, "animation.sampler"},
    {"channel", "sampler", Kind::index, R, "^samplers"},
    {"channel", "target", Kind::object, R, "channel.target"},
    {"channel.target", "node", Kind::index, O, "nodes"},
    {"channel.target", "path", Kind::string, R, "translation|rotation|scale|weights"},
    {"animation.sampler", "input", Kind::index, R, "accessors"},
    {"animation.sampler", "interpolation", Kind::string, O, "LINEAR|STEP|CUBICSPLINE"},
    {"animation.sampler", "output", Kind::index, R, "accessors"},
    {"buffer", "uri", Kind::string, O, ""},
    {"buffer", "byteLength", Kind::integer, R, ""},
    {"bufferView", "buffer", Kind::index, R, "buffers"},
    {"bufferView", "byteOffset", Kind::integer, O, ""},
    {"bufferView", "byteLength", Kind::integer, R, ""},
    {"bufferView", "byteStride", Kind::integer, O, ""},
    {"bufferView", "target", Kind::integer, O, "34962|34963"},
    {"camera", "type", Kind::string, R, "perspective|orthographic"},
    {"camera", "perspective", Kind::object, O, "perspective"},
    {"camera", "orthographic", Kind::object, O, "orthographic"},
    {"perspective", "aspectRatio", Kind::number, O, ""},
    {"perspective", "yfov", Kind::number, R, ""},
    {"perspective", "zfar", Kind::number, O, ""},
    {"perspective", "znear", Kind::number, R, ""},
    {"orthographic", "xmag", Kind::number, R, ""},
    {"orthographic", "ymag", Kind::number, R, ""},
    {"orthographic", "zfar", Kind::number, R, ""},
    {"orthographic", "znear", Kind::number, R, ""},
    {"image", "uri", Kind::string, O, ""},
    {"image", "mimeType", Kind::string, O, ""},
    {"image", "bufferView", Kind::index, O, "bufferViews"},
    {"material", "pbrMetallicRoughness", Kind::object, O, "pbrMetallicRoughness"},
    {"material", "normalTexture", Kind::object, O, "textureInfo"},
    {"material", "occlusionTexture", Kind::object, O, "textureInfo"},
    {"material", "emissiveTexture", Kind::object, O, "textureInfo"},
    {"material", "emissiveFactor", Kind::numbers, O, "3"},
    {"material", "alphaMode", Kind::string, O, "OPAQUE|MASK|BLEND"},
    {"material", "alphaCutoff", Kind::number, O, ""},
    {"material", "doubleSided", Kind::boolean, O, ""},
    {"pbrMetallicRoughness", "baseColorFactor", Kind::numbers, O, "4"},
    {"pbrMetallicRoughness", "baseColorTexture", Kind::object, O, "textureInfo"},
    {"pbrMetallicRoughness", "metallicFactor", Kind::number, O, ""},
    {"pbrMetallicRoughness", "roughnessFactor", Kind::number, O, ""},
    {"pbrMetallicRoughness", "metallicRoughnessTexture", Kind::object, O, "textureInfo"},
    {"textureInfo", "index", Kind::index, R, "textures"},
    {"textureInfo", "texCoord", Kind::integer, O, ""},
    {"textureInfo", "scale", Kind::number, O, ""},
    {"textureInfo", "strength", Kind::number, O, ""},
    {"mesh", "primitives", Kind::objects, R, "primitive"},
    {"mesh", "weights", Kind::numbers, O, ""},
    {"primitive", "attributes", Kind::indexObject, R, "accessors"},
    {"primitive", "indices", Kind::index, O, "accessors"},
    {"primitive", "material", Kind::index, O, "materials"},
    {"primitive", "mode", Kind::integer, O, "0|1|2|3|4|5|6"},
    {"primitive", "targets", Kind::indexObjects, O, "accessors"},
    {"node", "camera", Kind::index, O, "cameras"},
    {"node", "children", Kind::indices, O, "nodes"},
    {"node", "skin", Kind::index, O, "skins"},
    {"node", "matrix", Kind::numbers, O, "16"},
    {"node", "mesh", Kind::index, O, "meshes"},
    {"node", "rotation", Kind::numbers, O, "4"},
    {"node", "scale", Kind::numbers, O, "3"},
    {"node", "translation", Kind::numbers, O, "3"},
    {"node", "weights", Kind::numbers, O, ""},
    {"node", "extensions", Kind::object, O, "node.extensions"},
    {"node.extensions", "KHR_lights_punctual", Kind::object, O, "node.light"},
    {"node.light", "light", Kind::index, R, "extensions/KHR_lights_punctual/lights"},
    {"sampler", "magFilter", Kind::integer, O, "9728|9729"},
    {"sampler", "minFilter", Kind::integer, O, "9728|9729|9984|9985|9986|9987"},
    {"sampler", "wrapS", Kind::integer, O, "33071|33648|10497"},
    {"sampler", "wrapT", Kind::integer, O, "33071|33648|10497"},
    {"scene", "nodes", Kind::indices, O, "nodes"},
    {"skin", "inverseBindMatrices", Kind::index, O, "accessors"},
    {"skin", "skeleton", Kind::index, O, "nodes"},
    {"skin", "joints", Kind::indices, R, "nodes"},
    {"texture", "sampler", Kind::index, O, "samplers"},
    {"texture", "source", Kind::index, O, "images"},
};

class SchemaCheck {
 public:
  SchemaCheck(Collector& c, const Node& root) : c_(c), root_(root) {}

  // Every member of `obj` that the table lists for `schema`, and the objects below it. The
  // schemas nest at most six deep, so the recursion is bounded by the table.
  void object(const Node& obj, std::string_view schema, const Node* animation) {
    for (const Member& m : kMembers) {
      if (m.schema != schema) continue;
      std::optional<Node> v = obj.find(m.key);
      if (!v) {
        if (m.required)
          c_.add(obj.error(ErrorId::json_missing_key,
                           name(obj) + " is missing required key '" + std::string(m.key) + "'"));
        continue;
      }
      member(*v, m, schema == "animation" ? &obj : animation);
    }
  }

 private:
  void member(const Node& v, const Member& m, const Node* animation) {
    switch (m.kind) {
      case Kind::index: return index(v, m, animation);
      case Kind::integer:
        if (!v.value().is_number()) return c_.add(json::typeError(v, "an integer"));
        return allowed(v, v.value().dump(), v.value().dump(), m, ErrorId::json_out_of_range);
      case Kind::number:
        if (!v.value().is_number()) c_.add(json::typeError(v, "a number"));
        return;
      case Kind::string: return string(v, m);
      case Kind::boolean:
        if (!v.value().is_boolean()) c_.add(json::typeError(v, "true or false"));
        return;
      case Kind::numbers:
        if (!v.isArray()) return c_.add(json::typeError(v, "an array of numbers"));
        if (!m.target.empty() && std::to_string(v.size()) != m.target)
          return c_.add(
              v.error(ErrorId::json_type, name(v) + " has " + std::to_string(v.size()) +
                                              " numbers; the glTF specification asks for " +
                                              std::string(m.target)));
        for (const Node& e : v.children())
          if (!e.value().is_number()) c_.add(json::typeError(e, "a number"));
        return;
      case Kind::indices:
        if (!v.isArray()) return c_.add(json::typeError(v, "an array of indices"));
        for (const Node& e : v.children()) index(e, m, animation);
        return;
      case Kind::object:
        if (!v.isObject()) return c_.add(json::typeError(v, "an object"));
        return object(v, m.target, animation);
      case Kind::objects:
        if (!v.isArray()) return c_.add(json::typeError(v, "an array of objects"));
        for (const Node& e : v.children()) {
          if (!e.isObject())
            c_.add(json::typeError(e, "an object"));
          else
            object(e, m.target, animation);
        }
        return;
      case Kind::indexObject: return indexObject(v, m, animation);
      case Kind::indexObjects:
        if (!v.isArray()) return c_.add(json::typeError(v, "an array of objects"));
        for (const Node& e : v.children()) indexObject(e, m, animation);
        return;
    }
  }

  void string(const Node& v, const Member& m) {
    if (!v.isString()) return c_.add(json::typeError(v, "a string"));
    const std::string& s = v.value().get_ref<const std::string&>();
    allowed(v, s, quoteValue(s), m, ErrorId::json_unknown_choice);
  }

  // `value` is one of the values m.target lists; `shown` is how the message quotes it. A string
  // out of its choices is json_unknown_choice, an integer json_out_of_range.
  void allowed(const Node& v, const std::string& value, const std::string& shown, const Member& m,
               ErrorId id) {
    if (m.target.empty()) return;
    for (size_t start = 0; start <= m.target.size();) {
      const size_t bar = std::min(m.target.find('|', start), m.target.size());
      if (m.target.substr(start, bar - start) == value) return;
      start = bar + 1;
    }
    std::string values(m.target);
    std::replace(values.begin(), values.end(), '|', ' ');
    c_.add(v.error(id, name(v) + " is " + shown + "; the glTF specification allows: " + values));
  }

  void indexObject(const Node& v, const Member& m, const Node* animation) {
    if (!v.isObject()) return c_.add(json::typeError(v, "an object of accessor indices"));
    for (const Node& e : v.children()) index(e, m, animation);
  }

  // An index: a number (its integer range is gltf_fields.cpp's) below the length of its array.
  void index(const Node& v, const Member& m, const Node* animation) {
    if (!v.value().is_number()) return c_.add(json::typeError(v, "an index (an integer)"));
    const bool local = m.target.front() == '^';
    const std::string_view array = local ? m.target.substr(1) : m.target;
    std::optional<Node> target = local && animation ? animation->find(array) : find(array);
    const size_t size = target && target->isArray() ? target->size() : 0;
    const double i = v.value().get<double>();
    if (i < double(size)) return;
    const std::string where = local ? "the animation has " : "the file has ";
    c_.add(v.error(ErrorId::gltf_missing_object,
                   name(v) + " is " + v.value().dump() + ", but " + where +
                       (size == 0 ? "no " + std::string(array)
                                  : std::to_string(size) + " " + std::string(array) + " (0 to " +
                                        std::to_string(size - 1) + ")")));
  }

  // The value at `path` below the root: keys separated by '/'.
  std::optional<Node> find(std::string_view path) const {
    std::optional<Node> n = root_;
    for (size_t start = 0; n && start <= path.size();) {
      const size_t slash = std::min(path.find('/', start), path.size());
      n = n->find(path.substr(start, slash - start));
      start = slash + 1;
    }
    return n;
  }

  // A JSON pointer without the leading slash, which says where in the file an object is
  // ("meshes/16/primitives/0").
  static std::string name(const Node& n) {
    const std::string p = n.pointer();
    return p.empty() ? "the glTF root" : "'" + p.substr(1) + "'";
  }

  Collector& c_;
  const Node& root_;
};

}  // namespace

void checkSchema(Collector& c, const Node& root) {
  SchemaCheck(c, root).object(root, "glTF", nullptr);
}

}  // namespace fx::scene::detail
