// Animation time: play, pause, speed and scrub; the camera choice of the scene.
#include <imgui.h>

#include <string>

#include "app/panels.h"

namespace fx::viewer {

void drawTimePanel(ViewerState& s) {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(8, size.y - 72), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(size.x - 16, 64), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Time", nullptr, ImGuiWindowFlags_NoTitleBar)) {
    ImGui::End();
    return;
  }
  if (ImGui::Button(s.playing ? "Pause" : "Play", ImVec2(60, 0))) s.playing = !s.playing;
  ImGui::SameLine();
  if (ImGui::Button("|<")) s.time = 0.0;
  ImGui::SameLine();
  float t = float(s.time);
  ImGui::SetNextItemWidth(size.x * 0.45f);
  if (ImGui::SliderFloat("time (s)", &t, 0.0f, 60.0f, "%.2f")) s.time = t;
  ImGui::SameLine();
  float speed = float(s.speed);
  ImGui::SetNextItemWidth(80);
  if (ImGui::DragFloat("speed", &speed, 0.01f, 0.0f, 8.0f, "%.2fx")) s.speed = speed;

  // The scene's cameras: picking one reloads the scene renderer with it.
  if (const scene::Scene* scene = s.renderer.scene()) {
    const int count = int(scene->cameras.size());
    std::string current = s.camera < 0 ? "first / default" : "camera " + std::to_string(s.camera);
    ImGui::SetNextItemWidth(160);
    if (ImGui::BeginCombo("camera", current.c_str())) {
      if (ImGui::Selectable("first / default", s.camera < 0))
        s.camera = -1, s.orbit.reset(), s.sceneReloadRequested = true;
      for (int c = 0; c < count; ++c) {
        const std::string label = "camera " + std::to_string(c);
        if (ImGui::Selectable(label.c_str(), c == s.camera))
          s.camera = c, s.orbit.reset(), s.sceneReloadRequested = true;
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("Reset camera")) {
      s.orbit.reset();
      s.sceneReloadRequested = true;  // back to the file's camera
    }
    ImGui::SameLine();
    ImGui::TextDisabled("drag: orbit  right drag: pan  wheel: zoom");
  }
  ImGui::End();
}

}  // namespace fx::viewer
