// The chain: entries in order with enable, up/down, duplicate, remove and mask; the effect
// library to add from; save and reload.
#include <imgui.h>

#include "app/panels.h"

namespace fx::viewer {
namespace {

void drawEntry(ViewerState& s, int i) {
  const effect::ChainEntry& e = s.model.chain().entries[size_t(i)];
  ImGui::PushID(i);
  bool enabled = e.enabled;
  if (ImGui::Checkbox("##on", &enabled)) s.model.setEnabled(i, enabled);
  ImGui::SameLine();
  const std::string label = e.name.empty() ? e.effect : e.name + " (" + e.effect + ")";
  if (ImGui::Selectable(label.c_str(), s.selected == i, 0, ImVec2(140, 0))) s.selected = i;
  ImGui::SameLine();
  if (ImGui::ArrowButton("##up", ImGuiDir_Up) && s.model.move(i, i - 1)) s.selected = i - 1;
  ImGui::SameLine();
  if (ImGui::ArrowButton("##down", ImGuiDir_Down) && s.model.move(i, i + 1)) s.selected = i + 1;
  ImGui::SameLine();
  if (ImGui::SmallButton("dup")) s.model.duplicate(i);
  ImGui::SameLine();
  if (ImGui::SmallButton("x")) s.model.remove(i);
  ImGui::PopID();
}

void drawMask(ViewerState& s) {
  if (s.selected < 0 || s.selected >= s.model.size()) return;
  const std::string& mask = s.model.chain().entries[size_t(s.selected)].mask;
  ImGui::SetNextItemWidth(160);
  // "" is full screen; the others are the scene's masks (glTF extras.fx_mask).
  if (ImGui::BeginCombo("mask", mask.empty() ? "none (full screen)" : mask.c_str())) {
    if (ImGui::Selectable("none (full screen)", mask.empty())) s.model.setMask(s.selected, "");
    if (const scene::Scene* scene = s.renderer.scene())
      for (const scene::Mask& m : scene->masks)
        if (ImGui::Selectable(m.name.c_str(), m.name == mask)) s.model.setMask(s.selected, m.name);
    ImGui::EndCombo();
  }
}

void drawLibrary(ViewerState& s) {
  static int choice = 0;
  const std::vector<std::string> names = s.model.available();
  if (names.empty()) return;
  if (choice >= int(names.size())) choice = 0;
  ImGui::SetNextItemWidth(160);
  if (ImGui::BeginCombo("##library", names[size_t(choice)].c_str())) {
    for (int n = 0; n < int(names.size()); ++n)
      if (ImGui::Selectable(names[size_t(n)].c_str(), n == choice)) choice = n;
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("Add")) {
    // Inserted after the selection: usually before the tone mapper, where effects belong.
    const int at = s.selected >= 0 && s.selected < s.model.size() ? s.selected + 1 : -1;
    if (Status st = s.model.add(names[size_t(choice)], at); !st)
      for (const Error& e : st.errors()) s.errors.push_back(e.str());
    else
      s.selected = at < 0 ? s.model.size() - 1 : at;
  }
}

}  // namespace

void drawChainPanel(ViewerState& s) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 246), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Chain")) {
    ImGui::End();
    return;
  }
  ImGui::TextDisabled("%s", s.chainPath.c_str());
  for (int i = 0; i < s.model.size(); ++i) drawEntry(s, i);
  ImGui::Separator();
  drawLibrary(s);
  drawMask(s);
  if (ImGui::Button("Save")) s.saveRequested = true;
  ImGui::SameLine();
  if (ImGui::Button("Reload")) s.reloadRequested = true;
  ImGui::SameLine();
  ImGui::TextDisabled("Ctrl+S / F5");
  if (!s.status.empty()) ImGui::TextDisabled("%s", s.status.c_str());
  ImGui::End();
}

}  // namespace fx::viewer
