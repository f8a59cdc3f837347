// The executor's seam for the plan's `scene` pass. The executor knows nothing about glTF: it asks
// a ScenePassRenderer (engine/gl/scene implements one) to compile for the buffers the plan needs,
// then to render into the textures it allocated for them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace fx::gl {

struct FrameInputs;

// Which scene buffers the scene pass renders: scene.color always, the others only when a live
// pass reads them (graph::Plan::sceneBuffers).
struct ScenePassSetup {
  int width = 0, height = 0;
  bool depth = false, velocity = false, normal = false;
};

// The executor's textures for this frame; 0 where a buffer is not rendered.
struct SceneTargets {
  int width = 0, height = 0;
  uint32_t color = 0;     // RGBA16F (or RGBA32F at --precision fp32)
  uint32_t depth = 0;     // DEPTH_COMPONENT32F
  uint32_t velocity = 0;  // RG16F
  uint32_t normal = 0;    // RGBA16F
  bool operator==(const SceneTargets& o) const {
    return width == o.width && height == o.height && color == o.color && depth == o.depth &&
           velocity == o.velocity && normal == o.normal;
  }
  bool operator!=(const SceneTargets& o) const { return !(*this == o); }
};

class ScenePassRenderer {
 public:
  virtual ~ScenePassRenderer() = default;
  // From Executor::prepare: compile what `setup` needs. A failure keeps the running plan.
  [[nodiscard]] virtual Status prepare(const ScenePassSetup& setup) = 0;
  // The camera part of a frame's inputs (near, far, view-projections) at inputs.time, so that
  // effects see the same camera the scene was rendered with.
  virtual void fillCamera(FrameInputs& inputs, int width, int height) const = 0;
  // From Executor::runFrame, in plan order. Targets change only after a prepare.
  virtual void render(const FrameInputs& inputs, const SceneTargets& targets) = 0;
  // The scene's mask names, for chain entries with "mask" (chain_mask.h).
  [[nodiscard]] virtual std::vector<std::string> maskNames() const { return {}; }
  // A mask's world-space triangles at inputs.time: x, y, z per vertex, 3 vertices a triangle.
  virtual void maskTriangles(const std::string& mask, const FrameInputs& inputs,
                             std::vector<float>* xyz) const {
    (void)mask, (void)inputs;
    xyz->clear();
  }
};

}  // namespace fx::gl
