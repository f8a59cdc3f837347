#include "app/param_widgets.h"

#include <algorithm>
#include <cmath>

namespace fx::viewer {

WidgetSpec widgetFor(const effect::ParamDesc& desc) {
  using effect::ParamType;
  WidgetSpec w;
  w.label = desc.label.empty() ? desc.name : desc.label;
  w.components = effect::paramComponents(desc.type);
  const bool bounded = desc.hasMin && desc.hasMax;
  if (desc.hasMin) w.min = float(desc.min.v[0]);
  if (desc.hasMax) w.max = float(desc.max.v[0]);
  const double range = bounded ? desc.max.v[0] - desc.min.v[0] : 0.0;
  // Without a declared step: a hundredth of the range, else a small fixed speed.
  w.step = float(desc.step > 0 ? desc.step : (range > 0 ? range / 100.0 : 0.01));
  switch (desc.type) {
    case ParamType::bool_: w.kind = WidgetKind::checkbox; break;
    case ParamType::enum_:
      w.kind = WidgetKind::combo;
      w.choices = desc.choices;
      break;
    case ParamType::int_:
      w.kind = bounded ? WidgetKind::slider_int : WidgetKind::drag_int;
      w.step = float(desc.step > 0 ? desc.step : 1.0);
      w.format = "%d";
      break;
    case ParamType::color3: w.kind = WidgetKind::color3; break;
    case ParamType::color4: w.kind = WidgetKind::color4; break;
    case ParamType::file: w.kind = WidgetKind::path; break;
    case ParamType::float_:
      w.kind = bounded ? WidgetKind::slider_float : WidgetKind::drag_float;
      break;
    default:  // vec2..vec4: one drag per component
      w.kind = WidgetKind::drag_float;
      break;
  }
  if (w.kind == WidgetKind::slider_float || w.kind == WidgetKind::drag_float)
    w.format =
        w.step >= 1.0f ? "%.0f" : (w.step >= 0.1f ? "%.1f" : (w.step >= 0.01f ? "%.2f" : "%.3f"));
  return w;
}

const char* widgetKindName(WidgetKind kind) {
  switch (kind) {
    case WidgetKind::slider_float: return "slider_float";
    case WidgetKind::drag_float: return "drag_float";
    case WidgetKind::slider_int: return "slider_int";
    case WidgetKind::drag_int: return "drag_int";
    case WidgetKind::checkbox: return "checkbox";
    case WidgetKind::combo: return "combo";
    case WidgetKind::color3: return "color3";
    case WidgetKind::color4: return "color4";
    case WidgetKind::path: return "path";
  }
  return "?";
}

double snapToStep(double v, const effect::ParamDesc& desc, int component) {
  const size_t c = size_t(std::clamp(component, 0, 3));
  if (desc.step > 0) {
    const double base = desc.hasMin ? desc.min.v[c] : 0.0;
    v = base + std::round((v - base) / desc.step) * desc.step;
  }
  if (desc.hasMin) v = std::max(v, desc.min.v[c]);
  if (desc.hasMax) v = std::min(v, desc.max.v[c]);
  return v;
}

}  // namespace fx::viewer
