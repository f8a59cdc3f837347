// A compact dark style with opaque panels in kPanelColor, so screenshots are easy to check.
#include <imgui.h>

#include "app/panels.h"

namespace fx::viewer {

void applyStyle() {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.WindowPadding = ImVec2(8, 6);
  style.ItemSpacing = ImVec2(6, 4);
  style.WindowBorderSize = 1.0f;
  ImVec4* c = style.Colors;
  const ImVec4 panel(kPanelColor[0] / 255.0f, kPanelColor[1] / 255.0f, kPanelColor[2] / 255.0f,
                     1.0f);
  c[ImGuiCol_WindowBg] = panel;
  c[ImGuiCol_ChildBg] = panel;
  c[ImGuiCol_TitleBg] = ImVec4(0.09f, 0.12f, 0.20f, 1.0f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.16f, 0.26f, 0.46f, 1.0f);
  c[ImGuiCol_TitleBgCollapsed] = c[ImGuiCol_TitleBg];
  c[ImGuiCol_Header] = ImVec4(0.22f, 0.36f, 0.60f, 0.55f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.26f, 0.44f, 0.72f, 0.80f);
  c[ImGuiCol_FrameBg] = ImVec4(0.16f, 0.21f, 0.31f, 1.0f);
  c[ImGuiCol_PlotLines] = ImVec4(0.95f, 0.70f, 0.30f, 1.0f);
}

}  // namespace fx::viewer
