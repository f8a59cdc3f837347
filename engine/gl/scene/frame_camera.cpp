#include "engine/gl/scene/frame_camera.h"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>

#include "engine/gl/executor.h"

namespace fx::gl {

namespace {

void copyMatrix(const glm::mat4& m, float* out) { std::copy_n(glm::value_ptr(m), 16, out); }

// The inverse in double precision, then rounded: an orthographic or far-reaching projection has
// entries of very different sizes, and an fp32 inverse of it loses digits that the depth
// helpers of effects/common/camera.glsl would show.
glm::mat4 inverseOf(const glm::mat4& m) { return glm::mat4(glm::inverse(glm::dmat4(m))); }

}  // namespace

void setFrameCamera(const scene::SceneView& now, const scene::SceneView& before, FrameInputs& in) {
  in.nearPlane = now.znear;
  in.farPlane = now.zfar;
  copyMatrix(now.viewProj, in.viewProj);
  copyMatrix(before.viewProj, in.prevViewProj);
  copyMatrix(glm::inverse(now.viewProj), in.invViewProj);
  copyMatrix(now.view, in.view);
  copyMatrix(now.projection, in.proj);
  copyMatrix(inverseOf(now.view), in.invView);
  copyMatrix(inverseOf(now.projection), in.invProj);
}

}  // namespace fx::gl
