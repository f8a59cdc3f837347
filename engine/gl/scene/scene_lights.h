// KHR_lights_punctual lights of one frame, packed as the fragment shader's `Light` (std430).
// A scene without lights gets its default light (Scene::defaultLight).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace fx::gl {

struct GpuLight {
  glm::vec4 positionType;    // xyz world position; w: 0 directional, 1 point, 2 spot
  glm::vec4 directionRange;  // xyz: unit direction it shines along (local -Z); w: range, 0 none
  glm::vec4 color;           // rgb: colour x intensity
  glm::vec4 cone;            // spot: angle scale and offset (glTF's formulation)
};
static_assert(sizeof(GpuLight) == 64, "std430 layout");

[[nodiscard]] std::vector<GpuLight> packLights(const scene::Scene& scene,
                                               const scene::FrameTransforms& frame);

}  // namespace fx::gl
