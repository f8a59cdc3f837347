// GPU time per pass (rolling average of the timer queries), the frame total and its plot.
#include <imgui.h>

#include <algorithm>

#include "app/panels.h"

namespace fx::viewer {

void drawTimingPanel(ViewerState& s) {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x - 368, size.y * 0.5f + 16), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, size.y * 0.5f - 96), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Timing")) {
    ImGui::End();
    return;
  }
  const std::vector<float> plot = s.timing.framePlot();
  const float top = plot.empty() ? 1.0f : *std::max_element(plot.begin(), plot.end()) * 1.2f;
  ImGui::Text("GPU %.3f ms   CPU frame %.2f ms", s.timing.frameAverage(), s.timing.cpuAverage());
  ImGui::PlotLines("##gpu", plot.data(), int(plot.size()), 0, "GPU ms, last seconds", 0.0f,
                   std::max(top, 0.01f), ImVec2(ImGui::GetContentRegionAvail().x, 48));
  if (ImGui::BeginTable("passes", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    for (const gl::PassInfo& p : s.renderer.executor().passes()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(p.name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.3f ms", s.timing.passAverage(p.name));
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace fx::viewer
