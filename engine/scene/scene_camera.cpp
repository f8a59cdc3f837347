#include "engine/scene/scene_camera.h"
#include "engine/core/error_ids.h"

#include <algorithm>
#include <string>

namespace fx::scene {

Result<const Camera*> pickCamera(const Scene& scene, int index) {
  if (index < 0) return scene.cameras.empty() ? &scene.defaultCamera : &scene.cameras.front();
  if (size_t(index) >= scene.cameras.size())
    return makeError(
        ErrorId::scene_camera_missing, {scene.file, 0, 0},
        "camera " + std::to_string(index) + " does not exist: the scene has " +
            std::to_string(scene.cameras.size()) + " camera" +
            (scene.cameras.size() == 1 ? "" : "s") +
            (scene.cameras.empty() ? " (leave --camera out for the default camera)"
                                   : " (0.." + std::to_string(scene.cameras.size() - 1) + ")"));
  return &scene.cameras[size_t(index)];
}

SceneView viewAt(const Camera& camera, const FrameTransforms& frame, float viewportAspect) {
  Camera c = camera;
  c.aspectRatio = 0.0f;
  SceneView v;
  const glm::mat4 world = cameraWorld(camera, frame);
  v.view = glm::inverse(world);
  v.projection = projection(c, viewportAspect);
  v.viewProj = v.projection * v.view;
  v.position = glm::vec3(world[3]);
  const glm::vec3 z(world[2]);
  v.forward = glm::dot(z, z) > 0.0f ? -glm::normalize(z) : glm::vec3(0, 0, -1);
  v.perspective = camera.type == Camera::Type::perspective;
  v.znear = camera.znear;
  v.zfar = camera.zfar > 0.0f ? camera.zfar : kInfiniteFar;
  return v;
}

float preferredAspect(const Camera& camera) {
  if (camera.type == Camera::Type::perspective && camera.aspectRatio > 0.0f)
    return camera.aspectRatio;
  if (camera.type == Camera::Type::orthographic && camera.xmag > 0.0f && camera.ymag > 0.0f)
    return camera.xmag / camera.ymag;
  return 16.0f / 9.0f;
}

int viewportHeight(int width, float aspect) {
  return std::max(1, int(float(width) / std::max(aspect, 1e-3f) + 0.5f));
}

}  // namespace fx::scene
