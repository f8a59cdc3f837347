// Any resource of the plan on screen: the one picked in the plan panel (or here).
#include <imgui.h>

#include <algorithm>

#include "app/panels.h"

namespace fx::viewer {

void drawTextureView(ViewerState& s, uint32_t texture, int width, int height,
                     const std::string& caption) {
  if (s.inspect.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(350, 40), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 300), ImGuiCond_FirstUseEver);
  bool open = true;
  if (!ImGui::Begin("Texture", &open)) {
    ImGui::End();
    return;
  }
  const graph::Plan& plan = s.renderer.plan();
  if (ImGui::BeginCombo("resource", s.inspect.c_str())) {
    for (const graph::PlanResource& r : plan.resources)
      if (!r.culled && ImGui::Selectable(r.name.c_str(), r.name == s.inspect)) s.inspect = r.name;
    ImGui::EndCombo();
  }
  if (texture && width > 0 && height > 0) {
    ImGui::Text("%dx%d", width, height);
    if (!caption.empty()) ImGui::TextWrapped("%s", caption.c_str());
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float scale = std::min(avail.x / float(width), avail.y / float(height));
    // GL rows start at the bottom: flip v.
    ImGui::Image(reinterpret_cast<ImTextureID>(uintptr_t(texture)),
                 ImVec2(float(width) * scale, float(height) * scale), ImVec2(0, 1), ImVec2(1, 0));
  } else {
    ImGui::TextDisabled("not viewable (culled or not yet rendered)%s%s",
                        caption.empty() ? "" : ": ", caption.c_str());
  }
  ImGui::End();
  if (!open) s.inspect.clear();
}

}  // namespace fx::viewer
