// Parameters of the selected entry, one widget per declaration (param_widgets.h decides which).
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/panels.h"
#include "app/param_widgets.h"

namespace fx::viewer {
namespace {

// Draws the widget; true when the value changed.
bool drawWidget(const WidgetSpec& w, const effect::ParamDesc& desc, effect::ParamValue& v) {
  float f[4] = {float(v.v[0]), float(v.v[1]), float(v.v[2]), float(v.v[3])};
  const char* label = w.label.c_str();
  bool changed = false;
  switch (w.kind) {
    case WidgetKind::checkbox: {
      bool b = v.v[0] != 0.0;
      if ((changed = ImGui::Checkbox(label, &b))) v.v[0] = b ? 1.0 : 0.0;
      return changed;
    }
    case WidgetKind::combo: {
      int i = int(v.v[0]);
      const char* current =
          i >= 0 && i < int(w.choices.size()) ? w.choices[size_t(i)].c_str() : "?";
      if (ImGui::BeginCombo(label, current)) {
        for (int n = 0; n < int(w.choices.size()); ++n)
          if (ImGui::Selectable(w.choices[size_t(n)].c_str(), n == i)) {
            v.v[0] = n;
            changed = true;
          }
        ImGui::EndCombo();
      }
      return changed;
    }
    case WidgetKind::slider_int:
    case WidgetKind::drag_int: {
      int i = int(v.v[0]);
      changed = w.kind == WidgetKind::slider_int
                    ? ImGui::SliderInt(label, &i, int(w.min), int(w.max))
                    : ImGui::DragInt(label, &i, w.step, int(w.min), int(w.max));
      if (changed) v.v[0] = snapToStep(i, desc);
      return changed;
    }
    case WidgetKind::color3:
      changed = ImGui::ColorEdit3(label, f, ImGuiColorEditFlags_Float);
      break;
    case WidgetKind::color4:
      changed = ImGui::ColorEdit4(label, f, ImGuiColorEditFlags_Float);
      break;
    case WidgetKind::slider_float:
      changed = ImGui::SliderFloat(label, f, w.min, w.max, w.format);
      break;
    case WidgetKind::drag_float:
      changed = ImGui::DragScalarN(label, ImGuiDataType_Float, f, w.components, w.step,
                                   desc.hasMin ? &w.min : nullptr, desc.hasMax ? &w.max : nullptr,
                                   w.format);
      break;
    case WidgetKind::path:
      // Enter applies: a half-typed path would fail to load on every keystroke.
      return ImGui::InputText(label, &v.path, ImGuiInputTextFlags_EnterReturnsTrue);
  }
  if (changed)
    for (int c = 0; c < 4; ++c) v.v[c] = c < w.components ? snapToStep(f[c], desc, c) : v.v[c];
  return changed;
}

}  // namespace

void drawParamsPanel(ViewerState& s) {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(8, 262), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, size.y - 262 - 80), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Parameters")) {
    ImGui::End();
    return;
  }
  const effect::EffectDesc* desc = s.model.effectOf(s.selected);
  if (!desc) {
    ImGui::TextDisabled("select an entry of the chain");
    ImGui::End();
    return;
  }
  // The effect's description on hover: the widgets are what this panel is for.
  ImGui::TextColored(ImVec4(0.95f, 0.75f, 0.40f, 1.0f), "%s", desc->name.c_str());
  if (ImGui::IsItemHovered() && !desc->description.empty()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(380);
    ImGui::TextUnformatted(desc->description.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("right-click a value: back to its default");
  ImGui::PushItemWidth(170);
  for (const effect::ParamDesc& p : desc->params) {
    const effect::ParamValue* current = s.model.param(s.selected, p.name);
    if (!current) continue;
    effect::ParamValue v = *current;
    ImGui::PushID(p.name.c_str());
    if (drawWidget(widgetFor(p), p, v)) s.model.setParam(s.selected, p.name, v);
    if (ImGui::IsItemClicked(ImGuiMouseButton_Right)) s.model.resetParam(s.selected, p.name);
    if (!p.description.empty() && ImGui::IsItemHovered())
      ImGui::SetTooltip("%s", p.description.c_str());
    ImGui::PopID();
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace fx::viewer
