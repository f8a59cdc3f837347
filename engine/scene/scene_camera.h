// The camera a scene is seen from: one of the file's cameras (animated with its node) or the
// scene's default camera, projected at the viewport's aspect. Plain math, no GL: the scene pass
// renders with it and `fxgraph plan` computes the bounds of masked passes with it.
#pragma once

#include <glm/glm.hpp>

#include "engine/core/error.h"
#include "engine/scene/scene.h"

namespace fx::scene {

struct SceneView {
  glm::mat4 view{1.0f}, projection{1.0f}, viewProj{1.0f};
  glm::vec3 position{0.0f};  // world space
  glm::vec3 forward{0.0f, 0.0f, -1.0f};
  bool perspective = true;
  float znear = 0.1f, zfar = 100.0f;  // zfar: kInfiniteFar for an infinite perspective
};

// What an infinite far plane reports as fx_far.
inline constexpr float kInfiniteFar = 1.0e6f;

// `index` into scene.cameras; -1: the file's first camera, or the default camera when it has
// none. An index out of range is an error naming the file.
[[nodiscard]] Result<const Camera*> pickCamera(const Scene& scene, int index);

// The view at one frame. The file's aspectRatio is ignored so the image is never stretched: the
// vertical field of view (or ymag) is kept and the viewport's aspect widens or narrows it.
[[nodiscard]] SceneView viewAt(const Camera& camera, const FrameTransforms& frame,
                               float viewportAspect);

// The aspect a camera asks for (16:9 when it does not say), for a default render size.
[[nodiscard]] float preferredAspect(const Camera& camera);

// The width a scene renders at when the caller gives none.
inline constexpr int kDefaultViewportWidth = 1920;

// The height of a viewport `width` wide at `aspect` (width / height), rounded, at least 1: a
// scene's default render height.
[[nodiscard]] int viewportHeight(int width, float aspect);

}  // namespace fx::scene
