// Load and compile errors (file:line:col: message) until an apply succeeds; warnings below.
#include <imgui.h>

#include "app/panels.h"

namespace fx::viewer {

void drawErrorPanel(ViewerState& s) {
  if (s.errors.empty() && s.warnings.empty()) return;
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(346, size.y - 190), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(size.x - 346 - 376, 110), ImGuiCond_Always);
  ImGui::Begin(s.errors.empty() ? "Warnings###errors" : "Errors###errors");
  for (const std::string& e : s.errors) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.40f, 1.0f));
    ImGui::TextWrapped("%s", e.c_str());
    ImGui::PopStyleColor();
  }
  for (const std::string& w : s.warnings) ImGui::TextWrapped("%s", w.c_str());
  ImGui::End();
}

}  // namespace fx::viewer
