#include "engine/gl/scene/scene_lights.h"

#include <algorithm>
#include <cmath>

namespace fx::gl {

std::vector<GpuLight> packLights(const scene::Scene& scene, const scene::FrameTransforms& frame) {
  std::vector<GpuLight> out;
  auto add = [&](const scene::Light& l) {
    const glm::mat4 world = scene::lightWorld(l, frame);
    const glm::vec3 z(world[2]);
    const glm::vec3 dir = glm::dot(z, z) > 0.0f ? -glm::normalize(z) : glm::vec3(0, 0, -1);
    GpuLight g;
    // The shader's light types are Light::Type's values: directional 0, point 1, spot 2.
    g.positionType = glm::vec4(glm::vec3(world[3]), float(int(l.type)));
    g.directionRange = glm::vec4(dir, std::max(l.range, 0.0f));
    g.color = glm::vec4(l.color * l.intensity, 0.0f);
    // cd * scale + offset ramps from 0 at the outer cone to 1 at the inner cone.
    const float cosOuter = std::cos(l.outerConeAngle);
    const float scale = 1.0f / std::max(0.001f, std::cos(l.innerConeAngle) - cosOuter);
    g.cone = glm::vec4(scale, -cosOuter * scale, 0.0f, 0.0f);
    out.push_back(g);
  };
  if (scene.lights.empty()) {
    add(scene.defaultLight);
  } else {
    for (const scene::Light& l : scene.lights)
      if (l.node >= 0) add(l);  // a light no scene node carries does not shine
  }
  return out;
}

}  // namespace fx::gl
