// Instances of the default scene: shaded draws and named masks (a node's or mesh's
// extras.fx_mask), then the world bounds at t = 0 and the default camera and light that make
// every file visible (docs/scene.md states the framing rule).
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

Status buildInstances(const Context& ctx, Scene& scene) {
  for (int n : scene.nodeOrder) {
    const Node& node = scene.nodes[size_t(n)];
    if (!node.inScene || node.mesh < 0) continue;
    const Mesh& mesh = scene.meshes[size_t(node.mesh)];
    int skin = -1;
    if (node.skin >= 0) {
      skin = node.skin;
      const size_t joints = scene.skins[size_t(skin)].joints.size();
      for (const Primitive& p : mesh.primitives)
        for (const glm::u16vec4& j : p.joints)
          if (std::max({j.x, j.y, j.z, j.w}) >= joints)
            return ctx.error(ErrorId::gltf_skin_invalid, ptr("nodes", size_t(n)),
                             "mesh " + std::to_string(node.mesh) + " uses joint " +
                                 std::to_string(std::max({j.x, j.y, j.z, j.w})) + " but skin " +
                                 std::to_string(skin) + " has " + std::to_string(joints));
    }
    const std::string& maskName = node.mask.empty() ? mesh.mask : node.mask;
    if (maskName.empty()) {
      scene.draws.push_back({n, node.mesh, skin});
      continue;
    }
    auto it = std::find_if(scene.masks.begin(), scene.masks.end(),
                           [&](const Mask& m) { return m.name == maskName; });
    if (it == scene.masks.end()) it = scene.masks.insert(it, Mask{maskName, {}, {}});
    it->parts.push_back({n, node.mesh, skin});
  }
  return Ok{};
}

void computeBoundsAndDefaults(Scene& scene) {
  const FrameTransforms rest = evaluate(scene, 0.0);
  for (Mask& m : scene.masks) m.triangles = maskTriangles(scene, m, rest);

  // World AABB of the shaded draws at t = 0, skinned ones through their joints; masks count
  // only when nothing is shaded.
  bool any = false;
  glm::vec3 lo(0.0f), hi(0.0f);
  auto grow = [&](const glm::vec3& p) {
    lo = any ? glm::min(lo, p) : p;
    hi = any ? glm::max(hi, p) : p;
    any = true;
  };
  for (const Draw& d : scene.draws)
    for (const Primitive& p : scene.meshes[size_t(d.mesh)].primitives)
      for (const glm::vec3& v : worldPositions(d, p, rest)) grow(v);
  if (!any)
    for (const Mask& m : scene.masks)
      for (const glm::vec3& v : m.triangles) grow(v);
  if (!any) lo = glm::vec3(-0.5f), hi = glm::vec3(0.5f);
  scene.boundsMin = lo;
  scene.boundsMax = hi;

  // Default camera: 45 degrees vertical field of view, looking at the bounds' centre from the
  // +Z side, 15 degrees above, at the distance where the bounding sphere fills the height.
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  Camera& cam = scene.defaultCamera;
  cam = Camera{};
  cam.name = "default";
  cam.yfov = glm::radians(45.0f);
  const float distance = radius / std::sin(0.5f * cam.yfov);
  const float elevation = glm::radians(15.0f);
  const glm::vec3 dir(0.0f, std::sin(elevation), std::cos(elevation));
  cam.world = glm::inverse(glm::lookAt(centre + dir * distance, centre, glm::vec3(0, 1, 0)));
  cam.znear = 0.5f * (distance - radius);
  cam.zfar = 2.0f * (distance + radius);

  // Default light: a white directional "sun" from above, in front and to the right, shining
  // along (-0.4, -1, -0.6) normalised.
  Light& sun = scene.defaultLight;
  sun = Light{};
  sun.name = "default";
  sun.type = Light::Type::directional;
  sun.intensity = 3.0f;
  const glm::vec3 along = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.6f));
  sun.world = glm::inverse(glm::lookAt(centre - along * distance, centre, glm::vec3(0, 1, 0)));
  scene.ambient = glm::vec3(scene.lights.empty() ? 0.1f : 0.03f);
}

}  // namespace fx::scene::detail
