// GPU time (rolling averages of the timer queries): the frame total and its plot, each entry's
// cost beside its quality settings (app/entry_costs.h), and every pass.
#include <imgui.h>

#include <algorithm>

#include "app/entry_costs.h"
#include "app/panels.h"

namespace fx::viewer {
namespace {

// One row per entry: what the current settings cost. Quality settings, where the effect has
// them, are shown beside it, and their trade against error is in docs/speed-vs-error.md.
void drawEntryTable(ViewerState& s) {
  const std::vector<EntryCost> rows =
      entryCosts(s.model, s.renderer.chain().chain(), s.renderer.executor(), s.timing);
  if (!ImGui::BeginTable("entries", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp))
    return;
  ImGui::TableSetupColumn("entry");
  ImGui::TableSetupColumn("quality settings");
  ImGui::TableSetupColumn("ms");
  ImGui::TableHeadersRow();
  for (const EntryCost& r : rows) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.label.c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.quality.c_str());
    if (!r.quality.empty() && ImGui::IsItemHovered())
      ImGui::SetTooltip("speed against error of these settings: docs/speed-vs-error.md");
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", r.ms);
  }
  ImGui::EndTable();
}

}  // namespace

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
  drawEntryTable(s);
  if (ImGui::CollapsingHeader("Passes", ImGuiTreeNodeFlags_DefaultOpen) &&
      ImGui::BeginTable("passes", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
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
