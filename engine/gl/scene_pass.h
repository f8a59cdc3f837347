// What gives a chain its scene.color. A SceneSource is either an input image (image_source.h),
// uploaded as the imported scene.color, or a ScenePassRenderer: the executor's seam for the
// plan's `scene` pass, which knows nothing about glTF (engine/gl/scene implements one) and is
// asked to compile for the buffers the plan needs, then to render into the textures the executor
// allocated for them. ChainRenderer loads every chain on a source: one size rule, one
// files-to-watch rule.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/graph/plan.h"

namespace fx::gl {

struct FrameInputs;
class Executor;
class ScenePassRenderer;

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
};

class SceneSource {
 public:
  virtual ~SceneSource() = default;
  // The render size where the caller gives none: the width, then the height for a width (the
  // caller's or this one). An image's are its own; a scene's follow its camera's aspect.
  [[nodiscard]] virtual int defaultWidth() const = 0;
  [[nodiscard]] virtual int defaultHeight(int width) const = 0;
  // The files it was read from, for hot reload to watch; a change to one loads it again.
  [[nodiscard]] virtual std::vector<std::string> files() const = 0;
  // The scene pass it renders; null when it provides scene.color as an image.
  [[nodiscard]] virtual ScenePassRenderer* scenePass() { return nullptr; }
  // Before `executor` prepares `plan`: provide scene.color, as an import or as the scene pass.
  virtual void attach(Executor& executor, const graph::Plan& plan) = 0;
  // The camera part of a frame's inputs (near, far, view-projections) at inputs.time, so that
  // effects see the same camera the scene was rendered with. An image has none: the defaults.
  virtual void fillCamera(FrameInputs& inputs, int width, int height) const {
    (void)inputs, (void)width, (void)height;
  }
};

class ScenePassRenderer : public SceneSource {
 public:
  [[nodiscard]] ScenePassRenderer* scenePass() override { return this; }
  // The executor renders scene.color (not an earlier input image) by calling the rest.
  void attach(Executor& executor, const graph::Plan& plan) override;
  // From Executor::prepare: compile what `setup` needs. A failure keeps the running plan.
  [[nodiscard]] virtual Status prepare(const ScenePassSetup& setup) = 0;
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
