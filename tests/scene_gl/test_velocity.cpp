// scene.velocity: pixels per frame, +x right, +y up (docs/shading.md), from the previous frame's
// camera, node transforms and joints. Checked against analytic motion: the default scene's
// slider (a pure LINEAR translation at 1.4 m/s), a camera sliding past a quad, and static
// scenes, whose velocity is exactly zero.
#include <algorithm>
#include <cstring>

#include "tests/scene_gl/scene_gl_util.h"

namespace {

using fx::test::renderScene;

constexpr int kVelocityW = 160, kVelocityH = 90;

// The world point seen at pixel (x, y), y counted from the top, from scene.depth.
glm::vec3 worldAt(const fx::Image& depth, int x, int y, const glm::mat4& invViewProj) {
  const float d = depth.pixel(x, y)[0];
  const glm::vec4 ndc((float(x) + 0.5f) / float(kVelocityW) * 2.0f - 1.0f,
                      (float(kVelocityH - 1 - y) + 0.5f) / float(kVelocityH) * 2.0f - 1.0f,
                      2.0f * d - 1.0f, 1.0f);
  const glm::vec4 p = invViewProj * ndc;
  return glm::vec3(p) / p.w;
}

// Pixel-space motion of a world point moving from `before` to `now`.
glm::vec2 pixelMotion(const glm::vec3& now, const glm::vec3& before, const glm::mat4& viewProj,
                      const glm::mat4& prevViewProj) {
  const glm::vec4 a = viewProj * glm::vec4(now, 1.0f);
  const glm::vec4 b = prevViewProj * glm::vec4(before, 1.0f);
  return (glm::vec2(a) / a.w - glm::vec2(b) / b.w) * 0.5f * glm::vec2(kVelocityW, kVelocityH);
}

// A base64 glTF: a 2 x 2 m quad at z = 0 facing +Z, and a camera at (x, 0, 5) looking down -Z
// whose x goes LINEARLY from 0 to 1 m over 1 s.
std::string slidingCameraGltf() {
  std::vector<uint8_t> bin;
  auto put = [&](const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    bin.insert(bin.end(), b, b + n);
  };
  const float pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const uint16_t idx[] = {0, 1, 2, 0, 2, 3};
  const float times[] = {0, 1};
  const float xs[] = {0, 0, 5, 1, 0, 5};
  put(pos, sizeof pos);      // 0: 48
  put(nrm, sizeof nrm);      // 48: 48
  put(idx, sizeof idx);      // 96: 12
  put(times, sizeof times);  // 108: 8
  put(xs, sizeof xs);        // 116: 24
  static const char* k64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (size_t i = 0; i < bin.size(); i += 3) {
    const uint32_t v = uint32_t(bin[i]) << 16 |
                       (i + 1 < bin.size() ? uint32_t(bin[i + 1]) << 8 : 0) |
                       (i + 2 < bin.size() ? bin[i + 2] : 0);
    b64 += k64[v >> 18 & 63];
    b64 += k64[v >> 12 & 63];
    b64 += i + 1 < bin.size() ? k64[v >> 6 & 63] : '=';
    b64 += i + 2 < bin.size() ? k64[v & 63] : '=';
  }
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
  "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 0, 5]}],
  "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
  "animations": [{"samplers": [{"input": 3, "output": 4}],
                  "channels": [{"sampler": 0, "target": {"node": 1, "path": "translation"}}]}],
  "buffers": [{"byteLength": 140, "uri": "data:application/octet-stream;base64,)" +
         b64 + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96, "target": 34962},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 12, "target": 34963},
                  {"buffer": 0, "byteOffset": 108, "byteLength": 32}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
    {"bufferView": 0, "byteOffset": 48, "componentType": 5126, "count": 4, "type": "VEC3"},
    {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
    {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
    {"bufferView": 2, "byteOffset": 8, "componentType": 5126, "count": 2, "type": "VEC3"}]})";
}

}  // namespace

TEST_CASE("scene_gl: the slider's velocity matches its analytic motion") {
  // At t = 1 s the slider moves +x at 1.4 m/s (its LINEAR keys are at 0, 2 and 4 s); a frame
  // of dt = 0.1 s moves it 0.14 m, several pixels at 160x90.
  const double t = 1.0, dt = 0.1;
  auto f =
      renderScene(fx::test::defaultScene(), {"depth", "velocity"}, kVelocityW, kVelocityH, t, dt);
  REQUIRE_MESSAGE(f.ok(), fx::errorText(f));
  fx::gl::SceneRenderer& r = *f->renderer->sceneRenderer();
  const fx::gl::SceneView now = r.view(t, float(kVelocityW) / float(kVelocityH));
  const fx::gl::SceneView before = r.view(t - dt, float(kVelocityW) / float(kVelocityH));
  const glm::mat4 inv = glm::inverse(now.viewProj);
  // The slider: a 0.5 x 0.3 x 0.5 box centred at (-0.4 + 1.4 t, 2.7, -2).
  const glm::vec3 centre(float(-0.4 + 1.4 * t), 2.7f, -2.0f), half(0.25f, 0.15f, 0.25f);
  const glm::vec3 step(float(1.4 * dt), 0.0f, 0.0f);
  int checked = 0;
  double worst = 0.0;
  for (int y = 0; y < kVelocityH; ++y)
    for (int x = 0; x < kVelocityW; ++x) {
      if (f->depth.pixel(x, y)[0] >= 1.0f) continue;
      const glm::vec3 p = worldAt(f->depth, x, y, inv);
      if (glm::any(glm::greaterThan(glm::abs(p - centre), half + 1e-3f))) continue;
      const glm::vec2 expected = pixelMotion(p, p - step, now.viewProj, before.viewProj);
      const float* v = f->velocity.pixel(x, y);
      const double err = glm::length(glm::vec2(v[0], v[1]) - expected);
      // fp16 storage (2^-11 relative) and depth reconstruction: 0.01 px + 0.2 % of the motion.
      const double tol = 0.01 + 0.002 * glm::length(expected);
      CHECK_MESSAGE(err <= tol, "pixel " << x << "," << y << ": velocity (" << v[0] << ", " << v[1]
                                         << ") expected (" << expected.x << ", " << expected.y
                                         << ")");
      worst = std::max(worst, err);
      ++checked;
      CHECK(expected.x > 2.0f);  // it moves right, by pixels, not fractions of one
    }
  MESSAGE("slider: " << checked << " pixels, worst error " << worst << " px");
  CHECK(checked >= 30);
}

TEST_CASE("scene_gl: a moving camera gives the analytic screen motion") {
  const std::string file = fx::test::writeScratch("sliding_camera.gltf", slidingCameraGltf());
  const double dt = 0.1;
  auto f = renderScene(file, {"depth", "velocity"}, kVelocityW, kVelocityH, 0.5, dt);
  REQUIRE_MESSAGE(f.ok(), fx::errorText(f));
  // The camera moves +0.1 m per frame; the quad, 5 m ahead, moves left on screen by
  // 0.1 / 5 * (h / 2) / tan(yfov / 2) pixels, the same everywhere on it.
  const double expected = -0.1 / 5.0 * (kVelocityH / 2.0) / std::tan(0.4);
  int covered = 0;
  for (int y = 0; y < kVelocityH; ++y)
    for (int x = 0; x < kVelocityW; ++x) {
      const float* v = f->velocity.pixel(x, y);
      if (f->depth.pixel(x, y)[0] >= 1.0f) {
        CHECK(v[0] == 0.0f);  // cleared where nothing is drawn
        continue;
      }
      ++covered;
      CHECK(v[0] == doctest::Approx(expected).epsilon(2e-3));
      CHECK(std::abs(v[1]) <= 1e-3);
    }
  CHECK(covered > kVelocityW * kVelocityH / 10);  // the quad fills 12.5 % of the view
}

TEST_CASE("scene_gl: a static scene with a static camera has exactly zero velocity") {
  if (!fx::test::haveSamples()) return;
  for (const char* model : {"Box/Box.gltf", "Cameras/Cameras.gltf", "CornellBox/CornellBox.glb"}) {
    auto f = renderScene(fx::test::samplesDir() + "/" + model, {"depth", "velocity"}, kVelocityW,
                         kVelocityH, 0.3);
    REQUIRE_MESSAGE(f.ok(), fx::errorText(f));
    CHECK(fx::test::coverage(f->depth) > 0.05);
    size_t moving = 0;
    for (size_t k = 0; k < f->velocity.rgba.size(); k += 4)
      moving += (f->velocity.rgba[k] != 0.0f || f->velocity.rgba[k + 1] != 0.0f) ? 1 : 0;
    CHECK_MESSAGE(moving == 0, model);
  }
}

TEST_CASE("scene_gl: in the default scene only the animated objects move") {
  auto f =
      renderScene(fx::test::defaultScene(), {"velocity"}, kVelocityW, kVelocityH, 1.0, 1.0 / 60.0);
  REQUIRE_MESSAGE(f.ok(), fx::errorText(f));
  size_t moving = 0;
  for (size_t k = 0; k < f->velocity.rgba.size(); k += 4)
    moving += (f->velocity.rgba[k] != 0.0f || f->velocity.rgba[k + 1] != 0.0f) ? 1 : 0;
  const double share = double(moving) / double(kVelocityW * kVelocityH);
  MESSAGE("default scene: " << share * 100 << " % of pixels move");
  CHECK(share > 0.002);  // mover, slider, bouncer (the hopper's STEP holds still mid-key)
  CHECK(share < 0.05);   // the room, the walls and the camera stay put
}

TEST_CASE("scene_gl: skinning moves pixels of a node that itself stands still") {
  if (!fx::test::haveSamples()) return;
  // SimpleSkin animates only a joint's rotation; its mesh node has no animation.
  auto f = renderScene(fx::test::samplesDir() + "/SimpleSkin/SimpleSkin.gltf", {"velocity"},
                       kVelocityW, kVelocityH, 1.0, 0.1);
  REQUIRE_MESSAGE(f.ok(), fx::errorText(f));
  double fastest = 0.0;
  for (size_t k = 0; k < f->velocity.rgba.size(); k += 4)
    fastest = std::max(fastest, double(std::hypot(f->velocity.rgba[k], f->velocity.rgba[k + 1])));
  MESSAGE("SimpleSkin: fastest pixel " << fastest << " px per frame");
  CHECK(fastest > 0.5);
}
