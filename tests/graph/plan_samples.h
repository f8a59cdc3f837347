// A small hand-built Plan shared by the plan writer and plan diff tests.
#pragma once

#include <vector>

#include "engine/graph/plan.h"

namespace fx::graph::test {

inline PlanResource planResource(const char* name, Format f, int w, int h, int physical, int first,
                                 int last) {
  PlanResource r;
  r.name = name;
  r.format = f;
  r.width = w;
  r.height = h;
  r.physical = physical;
  r.first = first;
  r.last = last;
  return r;
}

inline PlanPass planPass(const char* name, const char* effect, std::vector<int> reads,
                         std::vector<int> writes) {
  PlanPass p;
  p.name = name;
  p.effect = effect;
  p.reads = std::move(reads);
  p.writes = std::move(writes);
  return p;
}

// bright -> taa (reads its own history) -> output; a culled debug branch; a side-effect readback.
inline Plan samplePlan() {
  Plan plan;
  plan.width = 64;
  plan.height = 32;
  plan.resources.push_back(planResource("scene.color", Format::rgba16f, 64, 32, -1, 0, 2));
  plan.resources.back().imported = true;
  plan.resources.push_back(planResource("half", Format::rgba16f, 32, 16, 0, 0, 1));
  plan.resources.push_back(planResource("taa", Format::rgba16f, 64, 32, 1, 1, 1));
  plan.resources.back().history = true;
  plan.resources.push_back(planResource("output", Format::rgba8, 64, 32, -1, 1, 3));
  plan.resources.back().imported = true;
  plan.resources.push_back(planResource("dead \"x\"", Format::r8, 64, 32, -1, -1, -1));
  plan.resources.back().culled = true;

  plan.passes.push_back(planPass("bright", "bloom", {0}, {1}));
  plan.passes.push_back(planPass("taa", "taa", {1, 2}, {2, 3}));
  plan.passes.push_back(planPass("debug", "", {0}, {4}));
  plan.passes.back().culled = true;
  plan.passes.push_back(planPass("readback", "", {3}, {}));
  plan.passes.back().sideEffect = true;

  PhysicalTexture t0;
  t0.id = 0;
  t0.width = 32;
  t0.height = 16;
  t0.bytes = 4096;
  t0.resources = {1};
  PhysicalTexture t1;
  t1.id = 1;
  t1.width = 64;
  t1.height = 32;
  t1.bytes = 32768;
  t1.history = true;
  t1.resources = {2};
  plan.physical = {t0, t1};
  plan.physicalBytes = 36864;
  plan.unaliasedBytes = 45056;
  plan.peakLiveBytes = 36864;  // half and taa, both alive at pass 1
  plan.sceneBuffers = {"scene.color"};
  return plan;
}

}  // namespace fx::graph::test
