// The viewer's mouse camera without a window: orbit, pan, zoom and reset keep the geometry they
// promise (target, distance, directions) and the camera matrix matches the orbit state.
#include <doctest/doctest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "app/orbit_camera.h"

using fx::viewer::OrbitCamera;

namespace {

constexpr float kPi = 3.14159265f;
constexpr float kRadiansPerPixel = 0.005f;  // orbit_camera.cpp

fx::scene::Camera lens(float yfov = 0.8f) {
  fx::scene::Camera c;
  c.yfov = yfov;
  c.znear = 0.05f;
  c.zfar = 200.0f;
  return c;
}

void checkNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) {
  CHECK(a.x == doctest::Approx(b.x).epsilon(eps).scale(1));
  CHECK(a.y == doctest::Approx(b.y).epsilon(eps).scale(1));
  CHECK(a.z == doctest::Approx(b.z).epsilon(eps).scale(1));
}

// The camera-to-world matrix's eye and viewing direction (-Z).
glm::vec3 eye(const fx::scene::Camera& c) { return glm::vec3(c.world[3]); }
glm::vec3 looking(const fx::scene::Camera& c) { return -glm::normalize(glm::vec3(c.world[2])); }

}  // namespace

TEST_CASE("orbit camera: starts where the view is, looking at a point ahead") {
  const glm::vec3 pos(1, 2, 6), fwd = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
  const OrbitCamera c = OrbitCamera::fromView(pos, fwd, 4.0f, lens());
  checkNear(c.position(), pos);
  checkNear(c.forward(), fwd);
  checkNear(c.target, pos + 4.0f * fwd);
  const fx::scene::Camera cam = c.toCamera();
  checkNear(eye(cam), pos);
  checkNear(looking(cam), fwd);
  CHECK(cam.yfov == doctest::Approx(0.8f));
  CHECK(cam.znear == doctest::Approx(0.05f));
  CHECK(cam.zfar == doctest::Approx(200.0f));
  CHECK(cam.node == -1);
  // A camera straight along -Z, as yaw 0 promises.
  const OrbitCamera z = OrbitCamera::fromView({0, 0, 5}, {0, 0, -1}, 5.0f, lens());
  CHECK(z.yaw == doctest::Approx(0.0f).scale(1));
  CHECK(z.pitch == doctest::Approx(0.0f).scale(1));
  checkNear(z.target, {0, 0, 0});
}

TEST_CASE("orbit camera: orbiting circles the target at the same distance") {
  OrbitCamera c = OrbitCamera::fromView({0, 0, 5}, {0, 0, -1}, 5.0f, lens());
  const glm::vec3 target = c.target;
  // A quarter turn to the right: from +Z around to -X, still looking at the target.
  c.orbit(0.5f * kPi / kRadiansPerPixel, 0);
  checkNear(c.target, target);
  checkNear(c.position(), {-5, 0, 0}, 1e-3f);
  checkNear(looking(c.toCamera()), {1, 0, 0}, 1e-3f);
  // The rest of the turn comes back to the start.
  c.orbit(1.5f * kPi / kRadiansPerPixel, 0);
  checkNear(c.position(), {0, 0, 5}, 1e-3f);
  // Dragging down looks down from above; the pitch stops short of the pole, where lookAt flips.
  c.orbit(0, 100);
  CHECK(c.position().y > 0.0f);
  CHECK(glm::length(c.position() - target) == doctest::Approx(5.0f));
  c.orbit(0, -1e6f);
  CHECK(c.pitch < 0.5f * kPi);
  CHECK(c.pitch > 1.5f);
  CHECK(std::isfinite(c.toCamera().world[0][0]));
  c.orbit(0, 1e6f);
  CHECK(c.pitch > -0.5f * kPi);
}

TEST_CASE("orbit camera: panning moves target and eye together, a pixel per pixel") {
  OrbitCamera c = OrbitCamera::fromView({0, 0, 5}, {0, 0, -1}, 5.0f, lens(0.8f));
  const glm::vec3 target = c.target, position = c.position();
  // A drag of the viewport's full height moves the view by its height at the target's distance.
  const float viewHeight = 2.0f * 5.0f * std::tan(0.4f);
  c.pan(0, 720, 720);
  checkNear(c.target, target + glm::vec3(0, viewHeight, 0));
  checkNear(c.position() - c.target, position - target);  // same direction and distance
  // Dragging right moves the scene right: the camera goes left (-X when looking down -Z).
  c.pan(360, -720, 720);
  checkNear(c.target, target + glm::vec3(-0.5f * viewHeight, 0, 0));
}

TEST_CASE("orbit camera: zoom scales the distance to the target, never through it") {
  OrbitCamera c = OrbitCamera::fromView({0, 0, 5}, {0, 0, -1}, 5.0f, lens());
  const glm::vec3 target = c.target;
  c.zoom(1);
  CHECK(c.distance == doctest::Approx(4.5f));
  checkNear(c.target, target);
  checkNear(c.position(), {0, 0, 4.5f});
  c.zoom(-1);
  CHECK(c.distance == doctest::Approx(5.0f));
  c.zoom(1000);
  CHECK(c.distance >= 1e-3f);
  CHECK(c.distance == doctest::Approx(1e-3f));
}

TEST_CASE("orbit camera: reset rebuilds the camera from the scene's view") {
  // The viewer resets by dropping its orbit camera; the next drag starts again at the file's
  // camera. Rebuilt from the same view, it is the camera it started as.
  const glm::vec3 pos(2, 1, 7), fwd = glm::normalize(glm::vec3(-0.2f, -0.1f, -1.0f));
  const OrbitCamera start = OrbitCamera::fromView(pos, fwd, 6.0f, lens());
  OrbitCamera c = start;
  c.orbit(120, -40);
  c.pan(30, 12, 600);
  c.zoom(3);
  CHECK(glm::length(c.position() - start.position()) > 0.1f);
  c = OrbitCamera::fromView(pos, fwd, 6.0f, lens());
  const glm::mat4 a = start.toCamera().world, b = c.toCamera().world;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row)
      CHECK(a[col][row] == doctest::Approx(b[col][row]).epsilon(1e-5).scale(1));
}
