// Which widget edits a parameter, from its declaration alone: the mapping the parameter panel
// draws and tests/viewer checks. Plain data, no ImGui.
#pragma once

#include <string>
#include <vector>

#include "engine/effect/effect.h"

namespace fx::viewer {

enum class WidgetKind {
  slider_float,  // a float with both bounds declared
  drag_float,    // a float or vector open on one side at least
  slider_int,
  drag_int,
  checkbox,
  combo,
  color3,
  color4,
  path  // a text field for a texture or LUT file
};

struct WidgetSpec {
  WidgetKind kind = WidgetKind::drag_float;
  int components = 1;
  float min = 0.0f, max = 0.0f;  // 0, 0: unbounded (ImGui's convention for drags)
  float step = 0.0f;             // drag speed, or the slider's snapping step; never 0
  std::string label;             // the declared label, else the parameter name
  std::vector<std::string> choices;
  const char* format = "%.3f";
};

[[nodiscard]] WidgetSpec widgetFor(const effect::ParamDesc& desc);
[[nodiscard]] const char* widgetKindName(WidgetKind kind);

// Snaps `v` to the declared step (counted from min) and clamps into the declared range.
[[nodiscard]] double snapToStep(double v, const effect::ParamDesc& desc, int component = 0);

}  // namespace fx::viewer
