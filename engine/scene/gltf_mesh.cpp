// Meshes: every primitive to an indexed triangle list with the attributes the renderer uses;
// strips and fans are triangulated, points and lines skipped (with a warning), normals and
// tangents generated where the file lacks them.
#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

template <class V, int N>
std::vector<V> toVectors(const Floats& f) {
  std::vector<V> out(f.count, V(0.0f));
  for (size_t i = 0; i < f.count; ++i)
    for (int c = 0; c < N && c < f.components; ++c)
      out[i][c] = f.v[i * size_t(f.components) + size_t(c)];
  return out;
}

// glTF 2.0 section 3.7.2.1: strip triangle i is {i, i+1+i%2, i+2-i%2}; fan i is {i+1, i+2, 0}.
std::vector<uint32_t> triangulate(const std::vector<uint32_t>& v, int mode) {
  std::vector<uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    out.assign(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 3 * 3));
  } else if (v.size() >= 3) {
    for (size_t i = 0; i + 2 < v.size(); ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
        out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
      else
        out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
    }
  }
  return out;
}

// Reads one primitive's attributes and indices into a Primitive, step by step; every step
// returns the first problem it finds, at the attribute or index list at fault.
struct PrimitiveReader {
  PrimitiveReader(const Context& c, const tinygltf::Primitive& i, const std::string& a,
                  const std::string& w)
      : ctx(c), in(i), at(a), what(w), attrs(a + "/attributes/") {}

  const Context& ctx;
  const tinygltf::Primitive& in;
  const std::string& at;    // the primitive's JSON pointer
  const std::string& what;  // "mesh 0 primitive 1", for messages
  const std::string attrs;
  size_t n = 0;  // vertices, from POSITION

  [[nodiscard]] int attr(const char* name) const {
    auto it = in.attributes.find(name);
    return it == in.attributes.end() ? -1 : it->second;
  }

  // An attribute other than POSITION: it must match POSITION's count.
  [[nodiscard]] Result<Floats> optional(const char* name, std::initializer_list<int> comps) const {
    auto f = readFloats(ctx, attr(name), comps, attrs + name, what + " " + name);
    if (f && f->count != n)
      return ctx.error(ErrorId::gltf_mesh_invalid, attrs + name,
                       what + " " + name + " has " + std::to_string(f->count) +
                           " elements but POSITION has " + std::to_string(n));
    return f;
  }

  Status positions(Primitive& p) {
    if (attr("POSITION") < 0)
      return ctx.error(ErrorId::gltf_mesh_invalid, at, what + " has no POSITION attribute");
    auto pos = readFloats(ctx, attr("POSITION"), {3}, attrs + "POSITION", what + " POSITION");
    if (!pos) return pos.errors();
    p.positions = toVectors<glm::vec3, 3>(pos.value());
    n = p.positions.size();
    return Ok{};
  }

  // NORMAL, TANGENT, TEXCOORD_0/1 and COLOR_0, each where present.
  Status surface(Primitive& p) const {
    if (attr("NORMAL") >= 0) {
      auto f = optional("NORMAL", {3});
      if (!f) return f.errors();
      p.normals = toVectors<glm::vec3, 3>(f.value());
      for (glm::vec3& v : p.normals)
        if (glm::dot(v, v) > 0.0f) v = glm::normalize(v);
    }
    if (attr("TANGENT") >= 0 && !p.normals.empty()) {  // without normals, tangents are ignored
      auto f = optional("TANGENT", {4});
      if (!f) return f.errors();
      p.tangents = toVectors<glm::vec4, 4>(f.value());
    }
    for (const char* uv : {"TEXCOORD_0", "TEXCOORD_1"}) {
      if (attr(uv) < 0) continue;
      auto f = optional(uv, {2});
      if (!f) return f.errors();
      (uv[9] == '0' ? p.uv0 : p.uv1) = toVectors<glm::vec2, 2>(f.value());
    }
    if (attr("COLOR_0") >= 0) {
      auto f = optional("COLOR_0", {3, 4});
      if (!f) return f.errors();
      p.colors = toVectors<glm::vec4, 4>(f.value());
      if (f->components == 3)
        for (glm::vec4& c : p.colors) c.a = 1.0f;
    }
    return Ok{};
  }

  // JOINTS_0 and WEIGHTS_0, only as a pair; weights are normalised to sum to 1.
  Status skinning(Primitive& p) const {
    if (attr("JOINTS_0") < 0 || attr("WEIGHTS_0") < 0) return Ok{};
    auto j = readUints(ctx, attr("JOINTS_0"), 4, attrs + "JOINTS_0", what + " JOINTS_0");
    if (!j) return j.errors();
    auto w = optional("WEIGHTS_0", {4});
    if (!w) return w.errors();
    if (j->size() != n * 4)
      return ctx.error(ErrorId::gltf_mesh_invalid, attrs + "JOINTS_0",
                       what + " JOINTS_0 does not match POSITION's count");
    p.joints.resize(n);
    for (size_t i = 0; i < n * 4; ++i) {
      if (j.value()[i] > 65535)
        return ctx.error(ErrorId::gltf_mesh_invalid, attrs + "JOINTS_0",
                         what + " JOINTS_0 holds a joint above 65535");
      p.joints[i / 4][int(i % 4)] = uint16_t(j.value()[i]);
    }
    p.weights = toVectors<glm::vec4, 4>(w.value());
    for (glm::vec4& wt : p.weights) {
      const float sum = wt.x + wt.y + wt.z + wt.w;
      wt = sum > 0.0f ? wt / sum : glm::vec4(1, 0, 0, 0);
    }
    return Ok{};
  }

  // The index list (0..n-1 without one), as triangles.
  Status indices(Primitive& p) const {
    std::vector<uint32_t> order;
    if (in.indices >= 0) {
      auto idx = readUints(ctx, in.indices, 1, at + "/indices", what + " indices");
      if (!idx) return idx.errors();
      order = std::move(idx).value();
      for (uint32_t i : order)
        if (i >= n)
          return ctx.error(ErrorId::gltf_mesh_invalid, at + "/indices",
                           what + " has index " + std::to_string(i) + " but only " +
                               std::to_string(n) + " vertices");
    } else {
      order.resize(n);
      for (size_t i = 0; i < n; ++i) order[i] = uint32_t(i);
    }
    const int mode = in.mode < 0 ? TINYGLTF_MODE_TRIANGLES : in.mode;
    if (mode == TINYGLTF_MODE_TRIANGLES && order.size() % 3 != 0)
      ctx.warn(what + ": " + std::to_string(order.size() % 3) + " trailing indices dropped");
    p.indices = triangulate(order, mode);
    return Ok{};
  }

  Status material(const Scene& scene, Primitive& p) const {
    if (in.material >= 0 && size_t(in.material) >= scene.materials.size())
      return ctx.error(ErrorId::gltf_missing_object, at + "/material",
                       what + ": material " + std::to_string(in.material) + " does not exist");
    p.material = in.material;
    return Ok{};
  }
};

Status readPrimitive(const Context& ctx, const Scene& scene, const tinygltf::Primitive& in,
                     const std::string& at, const std::string& what, Primitive& p) {
  PrimitiveReader r(ctx, in, at, what);
  if (Status s = r.positions(p); !s) return s;
  if (Status s = r.surface(p); !s) return s;
  if (Status s = r.skinning(p); !s) return s;
  if (Status s = r.indices(p); !s) return s;
  if (Status s = r.material(scene, p); !s) return s;
  p.boundsMin = p.boundsMax = r.n ? p.positions[0] : glm::vec3(0.0f);
  for (const glm::vec3& v : p.positions) {
    p.boundsMin = glm::min(p.boundsMin, v);
    p.boundsMax = glm::max(p.boundsMax, v);
  }
  return Ok{};
}

// Normals and tangents the file left out.
void generate(const Context& ctx, const Scene& scene, const std::string& what, Primitive& p) {
  if (p.normals.empty()) {
    if (ctx.options.smoothNormals) {
      generateSmoothNormals(p);
    } else {
      unweld(p);
      generateFlatNormals(p);
    }
    p.generatedNormals = true;
  }
  const Material& m = p.material >= 0 ? scene.materials[size_t(p.material)] : kDefaultMaterial;
  if (m.normalTexture.texture >= 0 && p.tangents.empty()) {
    if (!generateTangents(p, m.normalTexture.texCoord))
      ctx.warn(what + " has a normal map but no UVs to derive tangents from");
    p.generatedTangents = true;
  }
}

}  // namespace

Result<std::string> readMaskName(const Context& ctx, const std::string& pointer) {
  std::optional<json::Node> n = ctx.node(pointer + "/extras/fx_mask");
  if (!n) return std::string();
  if (!n->isString() || n->value().get<std::string>().empty())
    return n->error(ErrorId::gltf_mesh_invalid,
                    "extras.fx_mask must be a non-empty string (the mask's name)");
  return n->value().get<std::string>();
}

Status convertMeshes(const Context& ctx, Scene& scene) {
  const tinygltf::Model& m = *ctx.model;
  scene.meshes.resize(m.meshes.size());
  for (size_t i = 0; i < m.meshes.size(); ++i) {
    Mesh& mesh = scene.meshes[i];
    mesh.name = m.meshes[i].name;
    auto mask = readMaskName(ctx, ptr("meshes", i));
    if (!mask) return mask.errors();
    mesh.mask = mask.value();
    for (size_t k = 0; k < m.meshes[i].primitives.size(); ++k) {
      const tinygltf::Primitive& in = m.meshes[i].primitives[k];
      const std::string at = ptr("meshes", i) + "/primitives/" + std::to_string(k);
      const std::string what = "mesh " + std::to_string(i) + " primitive " + std::to_string(k);
      const int mode = in.mode < 0 ? TINYGLTF_MODE_TRIANGLES : in.mode;
      if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
        if (mode < 0 || mode > TINYGLTF_MODE_TRIANGLE_FAN)
          return ctx.error(ErrorId::gltf_mesh_invalid, at + "/mode",
                           what + ": unknown mode " + std::to_string(mode));
        ctx.warn(what + " draws points or lines; skipped (only triangles are rendered)");
        continue;
      }
      if (!in.targets.empty())
        ctx.warn(what + " has morph targets; they are ignored (the base shape is used)");
      Primitive p;
      if (Status s = readPrimitive(ctx, scene, in, at, what, p); !s) return s.errors();
      generate(ctx, scene, what, p);
      mesh.primitives.push_back(std::move(p));
    }
  }
  return Ok{};
}

}  // namespace fx::scene::detail
