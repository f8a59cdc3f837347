#include "app/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace fx::viewer {
namespace {
constexpr float kRadiansPerPixel = 0.005f;
constexpr float kMaxPitch = 1.55f;  // just short of straight up or down, where lookAt flips
}  // namespace

OrbitCamera OrbitCamera::fromView(const glm::vec3& position, const glm::vec3& forward,
                                  float distance, const scene::Camera& lens) {
  OrbitCamera c;
  const glm::vec3 f = glm::normalize(forward);
  c.distance = std::max(distance, 1e-3f);
  c.target = position + f * c.distance;
  c.pitch = std::asin(std::clamp(f.y, -1.0f, 1.0f));
  c.yaw = std::atan2(f.x, -f.z);
  c.yfov = lens.type == scene::Camera::Type::perspective ? lens.yfov : 0.7854f;
  c.znear = lens.znear;
  c.zfar = lens.zfar;
  return c;
}

glm::vec3 OrbitCamera::forward() const {
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

void OrbitCamera::orbit(float dx, float dy) {
  yaw += dx * kRadiansPerPixel;
  pitch = std::clamp(pitch - dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dx, float dy, float viewportHeight) {
  // One pixel moves the target by one pixel's worth of the view at the target's distance.
  const float perPixel = 2.0f * distance * std::tan(yfov * 0.5f) / std::max(viewportHeight, 1.0f);
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, f);
  target += (-dx * right + dy * up) * perPixel;
}

void OrbitCamera::zoom(float steps) {
  distance = std::max(distance * std::pow(0.9f, steps), 1e-3f);
}

scene::Camera OrbitCamera::toCamera() const {
  scene::Camera c;
  c.name = "orbit";
  c.type = scene::Camera::Type::perspective;
  c.yfov = yfov;
  c.znear = znear;
  c.zfar = zfar;
  c.node = -1;
  c.world = glm::inverse(glm::lookAt(position(), target, glm::vec3(0, 1, 0)));
  return c;
}

}  // namespace fx::viewer
