// Nodes and the hierarchy: every reference checked, one parent per node, no cycles (a node
// order with parents first, so evaluation never recurses), the default scene's roots, and mask
// names inherited down the tree.
#include <algorithm>
#include <cmath>
#include <deque>
#include <glm/gtc/type_ptr.hpp>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

bool finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}

Status readTransform(const Context& ctx, const tinygltf::Node& in, size_t i, Node& out) {
  const std::string at = ptr("nodes", i);
  const std::string what = "node " + std::to_string(i);
  auto sized = [&](const std::vector<double>& v, size_t n, const char* key) -> Status {
    if (v.empty() || (v.size() == n && finite(v))) return Ok{};
    return ctx.error(ErrorId::gltf_node_invalid, at + "/" + key,
                     what + "'s " + key + " must be " + std::to_string(n) + " finite numbers");
  };
  for (Status s : {sized(in.matrix, 16, "matrix"), sized(in.translation, 3, "translation"),
                   sized(in.rotation, 4, "rotation"), sized(in.scale, 3, "scale")})
    if (!s) return s.errors();
  if (!in.matrix.empty()) {
    out.hasMatrix = true;
    out.matrix = glm::mat4(glm::make_mat4(in.matrix.data()));  // column-major, as glm
  }
  if (!in.translation.empty())
    out.translation = glm::vec3(in.translation[0], in.translation[1], in.translation[2]);
  if (!in.scale.empty()) out.scale = glm::vec3(in.scale[0], in.scale[1], in.scale[2]);
  if (!in.rotation.empty()) {
    const glm::quat q(float(in.rotation[3]), float(in.rotation[0]), float(in.rotation[1]),
                      float(in.rotation[2]));
    const float len = glm::length(q);
    if (!(len > 1e-6f))
      return ctx.error(ErrorId::gltf_node_invalid, at + "/rotation", what + "'s rotation is zero");
    out.rotation = q / len;
  }
  return Ok{};
}

Status readLinks(const Context& ctx, const tinygltf::Node& in, size_t i, Node& out) {
  const tinygltf::Model& m = *ctx.model;
  const std::string at = ptr("nodes", i);
  const std::string what = "node " + std::to_string(i);
  auto check = [&](int index, size_t size, const char* key, const char* kind) -> Status {
    if (index < -1 || (index >= 0 && size_t(index) >= size))
      return ctx.error(ErrorId::gltf_missing_object, at + "/" + key,
                       what + "'s " + kind + " " + std::to_string(index) + " does not exist");
    return Ok{};
  };
  for (Status s : {check(in.mesh, m.meshes.size(), "mesh", "mesh"),
                   check(in.skin, m.skins.size(), "skin", "skin"),
                   check(in.camera, m.cameras.size(), "camera", "camera")})
    if (!s) return s.errors();
  out.mesh = in.mesh;
  out.skin = in.skin;
  out.camera = in.camera;
  const std::string lightAt = at + "/extensions/KHR_lights_punctual/light";
  if (std::optional<json::Node> l = ctx.node(lightAt)) {
    if (!l->value().is_number_integer() || l->value().get<int64_t>() < 0 ||
        size_t(l->value().get<int64_t>()) >= m.lights.size())
      return l->error(ErrorId::gltf_missing_object, what + "'s light does not exist");
    out.light = l->value().get<int>();
  }
  auto mask = readMaskName(ctx, at);
  if (!mask) return mask.errors();
  out.mask = mask.value();
  return Ok{};
}

}  // namespace

Status convertNodes(const Context& ctx, Scene& scene) {
  const tinygltf::Model& m = *ctx.model;
  const size_t count = m.nodes.size();
  scene.nodes.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const tinygltf::Node& in = m.nodes[i];
    Node& out = scene.nodes[i];
    out.name = in.name;
    if (Status s = readTransform(ctx, in, i, out); !s) return s.errors();
    if (Status s = readLinks(ctx, in, i, out); !s) return s.errors();
    for (size_t k = 0; k < in.children.size(); ++k) {
      const int c = in.children[k];
      const std::string at = ptr("nodes", i) + "/children/" + std::to_string(k);
      if (c < 0 || size_t(c) >= count)
        return ctx.error(
            ErrorId::gltf_missing_object, at,
            "node " + std::to_string(i) + "'s child " + std::to_string(c) + " does not exist");
      if (scene.nodes[size_t(c)].parent >= 0 || size_t(c) == i)
        return ctx.error(ErrorId::gltf_node_invalid, at,
                         "node " + std::to_string(c) + " has more than one parent (" +
                             std::to_string(i) + " and " +
                             std::to_string(scene.nodes[size_t(c)].parent) + ")");
      scene.nodes[size_t(c)].parent = int(i);
      out.children.push_back(c);
    }
  }

  // Parents before children, breadth first from the parentless nodes; whatever is left over
  // hangs in a cycle.
  std::deque<int> queue;
  for (size_t i = 0; i < count; ++i)
    if (scene.nodes[i].parent < 0) queue.push_back(int(i));
  while (!queue.empty()) {
    const int n = queue.front();
    queue.pop_front();
    scene.nodeOrder.push_back(n);
    Node& node = scene.nodes[size_t(n)];
    if (node.mask.empty() && node.parent >= 0) node.mask = scene.nodes[size_t(node.parent)].mask;
    for (int c : node.children) queue.push_back(c);
  }
  if (scene.nodeOrder.size() != count) {
    std::vector<bool> seen(count, false);
    for (int n : scene.nodeOrder) seen[size_t(n)] = true;
    size_t first = 0;
    while (seen[first]) ++first;
    return ctx.error(ErrorId::gltf_node_invalid, ptr("nodes", first),
                     "the node hierarchy has a cycle through node " + std::to_string(first));
  }

  // The default scene (or scene 0); a file without scenes shows every root node.
  if (!m.scenes.empty()) {
    const int which = m.defaultScene >= 0 ? m.defaultScene : 0;
    if (size_t(which) >= m.scenes.size())
      return ctx.error(ErrorId::gltf_missing_object, "/scene",
                       "scene " + std::to_string(which) + " does not exist");
    const std::vector<int>& roots = m.scenes[size_t(which)].nodes;
    for (size_t k = 0; k < roots.size(); ++k) {
      const int r = roots[k];
      const std::string at = ptr("scenes", size_t(which)) + "/nodes/" + std::to_string(k);
      if (r < 0 || size_t(r) >= count)
        return ctx.error(ErrorId::gltf_missing_object, at,
                         "scene root " + std::to_string(r) + " does not exist");
      if (scene.nodes[size_t(r)].parent >= 0)
        return ctx.error(ErrorId::gltf_node_invalid, at,
                         "scene root " + std::to_string(r) + " is a child of node " +
                             std::to_string(scene.nodes[size_t(r)].parent));
      scene.roots.push_back(r);
    }
  } else {
    for (size_t i = 0; i < count; ++i)
      if (scene.nodes[i].parent < 0) scene.roots.push_back(int(i));
  }
  for (int r : scene.roots) scene.nodes[size_t(r)].inScene = true;
  for (int n : scene.nodeOrder) {
    Node& node = scene.nodes[size_t(n)];
    if (node.parent >= 0 && scene.nodes[size_t(node.parent)].inScene) node.inScene = true;
  }
  return Ok{};
}

}  // namespace fx::scene::detail
