// The chain: entries in order with enable, up/down, duplicate, remove and mask; the effect
// library to add from; save and reload.
#include <imgui.h>

#include <algorithm>
#include <glm/glm.hpp>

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

// A new area starts at the scene's centre, a quarter of its extent wide (or a unit cube).
effect::ChainArea defaultArea(const ViewerState& s) {
  effect::ChainArea area;
  if (const scene::Scene* scene = s.renderer.scene()) {
    const glm::vec3 centre = 0.5f * (scene->boundsMin + scene->boundsMax);
    const glm::vec3 extent = scene->boundsMax - scene->boundsMin;
    const float edge = std::max(0.25f * std::max(extent.x, std::max(extent.y, extent.z)), 0.1f);
    area.center = {centre.x, centre.y, centre.z};
    area.size = {edge, edge, edge};
  }
  return area;
}

// "none", the scene's masks (glTF extras.fx_mask), the chain's own masks, or an area: a
// world-space box (centre and edge lengths) whose screen rectangle confines the effect.
void drawMask(ViewerState& s) {
  if (s.selected < 0 || s.selected >= s.model.size()) return;
  const effect::ChainEntry& entry = s.model.chain().entries[size_t(s.selected)];
  const std::string& mask = entry.mask;
  const std::string current = entry.area     ? "area"
                              : mask.empty() ? "none (full screen)"
                                             : mask.c_str();
  ImGui::SetNextItemWidth(160);
  if (ImGui::BeginCombo("mask", current.c_str())) {
    if (ImGui::Selectable("none (full screen)", mask.empty() && !entry.area))
      s.model.setMask(s.selected, "");
    if (const scene::Scene* scene = s.renderer.scene())
      for (const scene::Mask& m : scene->masks)
        if (ImGui::Selectable(m.name.c_str(), m.name == mask)) s.model.setMask(s.selected, m.name);
    for (const effect::ChainMask& m : s.model.chain().masks)
      if (ImGui::Selectable((m.name + " (chain)").c_str(), m.name == mask))
        s.model.setMask(s.selected, m.name);
    if (ImGui::Selectable("area", entry.area.has_value()) && !entry.area)
      s.model.setArea(s.selected, defaultArea(s));
    ImGui::EndCombo();
  }
  if (!entry.area) return;
  effect::ChainArea area = *entry.area;
  bool changed = false;
  ImGui::SetNextItemWidth(200);
  changed |= ImGui::DragFloat3("center", area.center.data(), 0.02f, -1e4f, 1e4f, "%.2f");
  ImGui::SetNextItemWidth(200);
  changed |= ImGui::DragFloat3("size", area.size.data(), 0.02f, 0.01f, 1e4f, "%.2f");
  if (changed) {
    for (float& v : area.size) v = std::max(v, 0.01f);  // typed values skip the drag's clamp
    s.model.setArea(s.selected, area);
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
