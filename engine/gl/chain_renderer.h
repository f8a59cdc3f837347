// A chain file, rendered: load -> expand -> compile -> prepare, then frames. Used by the CLI's
// render and bench commands and by the tests; a failed (re)load keeps the last good state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/image.h"
#include "engine/effect/program.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"

namespace fx::gl {

struct RenderSettings {
  int width = 0, height = 0;  // 0: the input image's size (with a scene: kSceneDefaultWidth)
  std::string input;          // image file; "" uses the chain's "input"
  Image inputImage;           // used instead of any file when it has pixels (benchmarks: noise)
  effect::PassMode mode = effect::PassMode::auto_;
  bool fp32 = false;                    // promote 16-bit float intermediates to 32-bit
  std::vector<std::string> searchPath;  // empty: effect::defaultEffectPath()
  bool timers = true;
  bool copyOnly = false;  // ignore the chain: one compute copy of the input (bench baseline)
  // Renders the chain's scene pass (engine/gl/scene: SceneChainRenderer sets it). Not owned.
  // When set, no input image is read: the scene renders scene.color and the buffers read.
  ScenePassRenderer* scene = nullptr;
  float sceneAspect = 16.0f / 9.0f;  // with a scene and no height: height = width / aspect
};

inline constexpr int kSceneDefaultWidth = 1920;

// The executor options a chain renders with under `settings` (--mode, timers).
[[nodiscard]] inline ExecutorOptions executorOptionsFor(const RenderSettings& settings) {
  ExecutorOptions options;
  options.force = settings.mode;
  options.timers = settings.timers;
  return options;
}

class ChainRenderer {
 public:
  // Errors carry file:line:col; warnings (clamped parameters) are in warnings().
  [[nodiscard]] Status load(const std::string& chainPath, const RenderSettings& settings);
  // The same in two steps, for callers that compare the expansion with the running chain first
  // (hot reload: effect::sameStructure, then updateUniforms instead of a prepare).
  [[nodiscard]] static Result<effect::ExpandedChain> expand(const std::string& chainPath,
                                                            const RenderSettings& settings);
  [[nodiscard]] Status load(effect::ExpandedChain chain, const std::string& chainPath,
                            const RenderSettings& settings);
  // Only parameter values changed: `chain` has the running chain's structure
  // (effect::sameStructure). Refreshes the uniforms; nothing is allocated or compiled.
  void updateUniforms(effect::ExpandedChain chain);

  void renderFrame(double time, double deltaTime);

  [[nodiscard]] int width() const { return plan_.width; }
  [[nodiscard]] int height() const { return plan_.height; }
  [[nodiscard]] const graph::Plan& plan() const { return plan_; }
  [[nodiscard]] const effect::ExpandedChain& chain() const { return chain_; }
  [[nodiscard]] const std::vector<effect::Warning>& warnings() const { return chain_.warnings; }
  [[nodiscard]] Executor& executor() { return executor_; }

 private:
  [[nodiscard]] Status loadScene(effect::ExpandedChain chain, const RenderSettings& settings);
  [[nodiscard]] Status finish(effect::ExpandedChain chain, graph::Plan plan,
                              const RenderSettings& settings, ScenePassRenderer* scene);

  Executor executor_;
  effect::ExpandedChain chain_;
  graph::Plan plan_;
  FrameInputs frame_;
  ScenePassRenderer* scene_ = nullptr;
};

}  // namespace fx::gl
