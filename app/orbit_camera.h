// The viewer's mouse camera: orbit around a target, pan it, zoom towards it. Plain maths (no
// window, no GL) so tests/viewer checks it; the viewer hands toCamera() to the scene renderer.
#pragma once

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace fx::viewer {

struct OrbitCamera {
  glm::vec3 target{0.0f};
  float yaw = 0.0f, pitch = 0.0f;  // radians; yaw 0 looks down -Z
  float distance = 5.0f;
  float yfov = 0.7854f, znear = 0.1f, zfar = 0.0f;

  // Starts where a view is: position and forward, looking at a point `distance` ahead.
  static OrbitCamera fromView(const glm::vec3& position, const glm::vec3& forward, float distance,
                              const scene::Camera& lens);
  void orbit(float dxPixels, float dyPixels);
  void pan(float dxPixels, float dyPixels, float viewportHeight);
  void zoom(float wheelSteps);

  [[nodiscard]] glm::vec3 forward() const;
  [[nodiscard]] glm::vec3 position() const { return target - forward() * distance; }
  [[nodiscard]] scene::Camera toCamera() const;
};

}  // namespace fx::viewer
