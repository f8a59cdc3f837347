// The mouse camera: the first drag starts an orbit camera where the scene camera is, then every
// move hands it to the scene renderer (the effects see it through fillCamera).
#include <imgui.h>

#include <algorithm>
#include <glm/glm.hpp>

#include "app/panels.h"

namespace fx::viewer {

void handleCameraMouse(ViewerState& s) {
  gl::SceneRenderer* renderer = s.renderer.sceneRenderer();
  const ImGuiIO& io = ImGui::GetIO();
  if (!renderer || io.WantCaptureMouse) return;
  const bool orbit = ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f);
  const bool pan = ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
                   ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f);
  if (!orbit && !pan && io.MouseWheel == 0.0f) return;
  if (!s.orbit) {
    const float aspect = float(s.renderer.width()) / float(std::max(s.renderer.height(), 1));
    const gl::SceneView view = renderer->view(s.time, aspect);
    float distance = 5.0f;
    if (const scene::Scene* scene = s.renderer.scene()) {
      // Orbit around the scene's centre as seen along the view: its distance ahead.
      const glm::vec3 centre = 0.5f * (scene->boundsMin + scene->boundsMax);
      distance = std::max(glm::dot(centre - view.position, view.forward), 0.5f);
    }
    s.orbit = OrbitCamera::fromView(view.position, view.forward, distance, renderer->camera());
  }
  if (orbit) s.orbit->orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (pan) s.orbit->pan(io.MouseDelta.x, io.MouseDelta.y, io.DisplaySize.y);
  if (io.MouseWheel != 0.0f) s.orbit->zoom(io.MouseWheel);
  renderer->setCustomCamera(s.orbit->toCamera());
}

}  // namespace fx::viewer
