// The parameter panel's widgets from effect declarations, and the viewer's arguments.
#include <doctest/doctest.h>

#include "app/chain_model.h"
#include "app/param_widgets.h"
#include "app/timing_history.h"
#include "app/viewer_args.h"

using namespace fx::viewer;
using fx::effect::ParamDesc;
using fx::effect::ParamType;

namespace {
ParamDesc desc(ParamType t, bool bounded, double step = 0) {
  ParamDesc d;
  d.name = "p";
  d.type = t;
  d.hasMin = d.hasMax = bounded;
  d.min.v[0] = 0;
  d.max.v[0] = 2;
  d.step = step;
  return d;
}
}  // namespace

TEST_CASE("param widgets: type to widget kind, range and step") {
  WidgetSpec w = widgetFor(desc(ParamType::float_, true));
  CHECK(w.kind == WidgetKind::slider_float);
  CHECK(w.min == 0.0f);
  CHECK(w.max == 2.0f);
  CHECK(w.step == doctest::Approx(0.02));
  CHECK(widgetFor(desc(ParamType::float_, false)).kind == WidgetKind::drag_float);
  CHECK(widgetFor(desc(ParamType::float_, true, 0.5)).step == 0.5f);
  w = widgetFor(desc(ParamType::int_, true));
  CHECK(w.kind == WidgetKind::slider_int);
  CHECK(w.step == 1.0f);
  CHECK(widgetFor(desc(ParamType::int_, false)).kind == WidgetKind::drag_int);
  CHECK(widgetFor(desc(ParamType::bool_, false)).kind == WidgetKind::checkbox);
  CHECK(widgetFor(desc(ParamType::color3, true)).kind == WidgetKind::color3);
  CHECK(widgetFor(desc(ParamType::color4, true)).kind == WidgetKind::color4);
  CHECK(widgetFor(desc(ParamType::file, false)).kind == WidgetKind::path);
  w = widgetFor(desc(ParamType::vec3, false));
  CHECK(w.kind == WidgetKind::drag_float);
  CHECK(w.components == 3);
  ParamDesc e = desc(ParamType::enum_, false);
  e.choices = {"reinhard", "aces_hill"};
  e.label = "Operator";
  w = widgetFor(e);
  CHECK(w.kind == WidgetKind::combo);
  CHECK(w.choices == e.choices);
  CHECK(w.label == "Operator");
  CHECK(snapToStep(1.26, desc(ParamType::float_, true, 0.25)) == doctest::Approx(1.25));
  CHECK(snapToStep(7.0, desc(ParamType::float_, true)) == 2.0);
}

TEST_CASE("param widgets: every parameter of the default chain's effects maps to a widget") {
  ChainModel m({std::string(FXGRAPH_SOURCE_DIR) + "/effects"});
  REQUIRE(m.load(std::string(FXGRAPH_SOURCE_DIR) + "/assets/chains/default.json"));
  const fx::effect::EffectDesc* tonemap = m.effectOf(6);
  REQUIRE(tonemap);
  const ParamDesc* op = tonemap->findParam("operator");
  REQUIRE(op);
  CHECK(widgetFor(*op).kind == WidgetKind::combo);
  const ParamDesc* lut = m.effectOf(4)->findParam("lut");
  REQUIRE(lut);
  CHECK(widgetFor(*lut).kind == WidgetKind::path);
  const ParamDesc* color = m.effectOf(5)->findParam("color_a");
  REQUIRE(color);
  CHECK(widgetFor(*color).kind == WidgetKind::color3);
  const ParamDesc* levels = m.effectOf(3)->findParam("levels");
  REQUIRE(levels);
  CHECK(widgetFor(*levels).kind == WidgetKind::slider_int);
  CHECK(widgetFor(*levels).min == float(levels->min.v[0]));
  CHECK(widgetFor(*levels).max == float(levels->max.v[0]));
  const ParamDesc* quality = m.effectOf(0)->findParam("quality");  // ssao
  REQUIRE(quality);
  CHECK(widgetFor(*quality).kind == WidgetKind::combo);
  const ParamDesc* focus = m.effectOf(1)->findParam("focus_distance");  // depth_of_field
  REQUIRE(focus);
  CHECK(widgetFor(*focus).kind == WidgetKind::slider_float);
}

TEST_CASE("viewer: arguments and timing averages") {
  const char* argv[] = {"v",     "c.json", "--frames", "30", "--screenshot",
                        "o.png", "--size", "960x540"};
  auto a = parseViewerArgs(8, argv);
  REQUIRE(a);
  CHECK(a->chain == "c.json");
  CHECK(a->frames == 30);
  CHECK(a->screenshot == "o.png");
  CHECK(a->width == 960);
  CHECK(a->height == 540);
  const char* inspect[] = {"v", "--inspect", "bloom/down[1]"};
  CHECK(parseViewerArgs(3, inspect)->inspect == "bloom/down[1]");
  CHECK(a->showUi);
  const char* noUi[] = {"v", "--no-ui"};
  CHECK_FALSE(parseViewerArgs(2, noUi)->showUi);
  const char* bad[] = {"v", "--size", "12"};
  CHECK(!parseViewerArgs(3, bad));
  const char* unknown[] = {"v", "--nope"};
  CHECK(!parseViewerArgs(2, unknown));
  TimingHistory t(3);
  for (double v : {1.0, 2.0, 3.0, 4.0}) t.addPass("p", v);
  CHECK(t.passAverage("p") == doctest::Approx(3.0));
  t.addFrame(2.0, 1.0);
  CHECK(t.framePlot().size() == 1);
}
