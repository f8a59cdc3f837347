// The compiled plan: passes in order (culled greyed) with inputs, outputs and physical
// textures, and the live bounds of masked and area passes; the physical textures; memory;
// scene buffers. Click a resource to view it.
#include <imgui.h>

#include <string>

#include "app/panels.h"

namespace fx::viewer {
namespace {

void resourceButton(ViewerState& s, const graph::Plan& plan, int r) {
  const graph::PlanResource& res = plan.resources[size_t(r)];
  std::string label = res.name;
  if (res.physical >= 0)
    label += " [#" + std::to_string(plan.physical[size_t(res.physical)].id) + "]";
  ImGui::SameLine();
  if (ImGui::SmallButton(label.c_str())) s.inspect = res.name;
}

// The live rectangle a masked or area pass wrote in the last frame; "" for a whole-output pass.
std::string liveBounds(ViewerState& s, const graph::PlanPass& pass) {
  gl::Executor& ex = s.renderer.executor();
  for (size_t k = 0; k < ex.passes().size(); ++k) {
    const gl::PassInfo& info = ex.passes()[k];
    if (info.name != pass.name) continue;
    const PixelRect b = ex.passBounds(int(k));
    if (b == fullRect(info.width, info.height)) return "";
    return b.empty() ? "  bounds: empty"
                     : "  bounds " + std::to_string(b.width()) + "x" + std::to_string(b.height()) +
                           " at " + std::to_string(b.x0) + "," + std::to_string(b.y0);
  }
  return "";
}

std::string megabytes(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
  return text;
}

}  // namespace

void drawPlanPanel(ViewerState& s) {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x - 368, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, size.y * 0.5f), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Plan")) {
    ImGui::End();
    return;
  }
  const graph::Plan& plan = s.renderer.plan();
  ImGui::Text("%dx%d  memory %s physical / %s unaliased", plan.width, plan.height,
              megabytes(plan.physicalBytes).c_str(), megabytes(plan.unaliasedBytes).c_str());
  std::string scene;
  for (const std::string& b : plan.sceneBuffers) scene += (scene.empty() ? "" : ", ") + b;
  ImGui::Text("scene buffers: %s", scene.empty() ? "none" : scene.c_str());
  if (ImGui::CollapsingHeader("Passes", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (size_t i = 0; i < plan.passes.size(); ++i) {
      const graph::PlanPass& p = plan.passes[i];
      ImGui::PushID(int(i));
      if (p.culled) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.45f, 0.45f, 0.5f, 1.0f));
      const bool open = ImGui::TreeNode(p.name.c_str(), "%zu %s%s%s", i, p.name.c_str(),
                                        p.culled ? " (culled)" : "", liveBounds(s, p).c_str());
      if (p.culled) ImGui::PopStyleColor();
      if (open) {
        ImGui::TextDisabled("in");
        for (int r : p.reads) resourceButton(s, plan, r);
        ImGui::TextDisabled("out");
        for (int r : p.writes) resourceButton(s, plan, r);
        ImGui::TreePop();
      }
      ImGui::PopID();
    }
  }
  if (ImGui::CollapsingHeader("Physical textures")) {
    for (const graph::PhysicalTexture& t : plan.physical) {
      ImGui::Text("#%d %dx%d %s %s%s", t.id, t.width, t.height,
                  std::string(graph::formatName(t.format)).c_str(), megabytes(t.bytes).c_str(),
                  t.history ? " history" : "");
      std::string shared;
      for (int r : t.resources)
        shared += (shared.empty() ? "" : ", ") + plan.resources[size_t(r)].name;
      ImGui::TextDisabled("   %s", shared.c_str());
    }
  }
  ImGui::End();
}

}  // namespace fx::viewer
