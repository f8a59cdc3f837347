// Hot-reload and compile errors (file:line:col: message) from the HotReloader, kept until a
// reload succeeds; then the viewer's own errors (saving, screenshots), then warnings.
#include <imgui.h>

#include "app/panels.h"

namespace fx::viewer {

void drawErrorPanel(ViewerState& s) {
  static const Errors kNone;
  const Errors& reload = s.reloader ? s.reloader->errors() : kNone;
  const bool anyError = !reload.empty() || !s.errors.empty();
  if (!anyError && s.warnings.empty()) return;
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(346, size.y - 190), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(size.x - 346 - 376, 110), ImGuiCond_Always);
  ImGui::Begin(anyError ? "Errors###errors" : "Warnings###errors");
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.40f, 1.0f));
  for (const Error& e : reload) ImGui::TextWrapped("%s", e.str().c_str());
  for (const std::string& e : s.errors) ImGui::TextWrapped("%s", e.c_str());
  ImGui::PopStyleColor();
  if (!reload.empty()) ImGui::TextDisabled("the last good state keeps running; save a fix");
  for (const std::string& w : s.warnings) ImGui::TextWrapped("%s", w.c_str());
  ImGui::End();
}

}  // namespace fx::viewer
