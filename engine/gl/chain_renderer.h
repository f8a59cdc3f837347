// A chain, rendered: read -> expand -> compile -> prepare, then frames. Used by the CLI's render
// and bench commands, the viewer and the tests; a failed (re)load keeps the last good state.
// Every chain renders on a SceneSource (scene_pass.h) that gives it scene.color, its default
// size and the files to watch: the caller's scene, else the input image the settings or the
// chain name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/image.h"
#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"
#include "engine/effect/program.h"
#include "engine/gl/executor.h"
#include "engine/gl/image_source.h"
#include "engine/graph/plan.h"

namespace fx::gl {

struct RenderSettings {
  int width = 0, height = 0;  // 0: the source's (an input image's size; a scene's, scene_pass.h)
  std::string input;          // image file; "" uses the chain's "input"
  Image inputImage;           // used instead of any file when it has pixels (benchmarks: noise)
  // How the chain expands: --mode, --compute-shape, --no-fuse, --no-tile, --no-levels and
  // --precision fp32. Its scenePass and masks are the renderer's to set: they follow `scene`.
  effect::ExpandOptions expand;
  graph::AliasStrategy alias = graph::AliasStrategy::viewClass;  // --alias
  std::vector<std::string> searchPath;  // empty: effect::defaultEffectPath()
  bool timers = true;
  bool copyOnly = false;  // ignore the chain: one compute copy of the input (bench baseline)
  // What gives scene.color (engine/gl/scene: SceneChainRenderer sets its glTF scene). Not
  // owned. Null: the input image above, else the chain's "input".
  SceneSource* scene = nullptr;
};

// The executor options a chain renders with under `settings` (--mode goes to the expansion).
[[nodiscard]] inline ExecutorOptions executorOptionsFor(const RenderSettings& settings) {
  ExecutorOptions options;
  options.timers = settings.timers;
  return options;
}

class ChainRenderer {
 public:
  // Errors carry file:line:col (the source's path for a chain in memory); warnings (clamped
  // parameters) are in warnings().
  [[nodiscard]] Status load(const effect::ChainSource& source, const RenderSettings& settings);
  [[nodiscard]] Status load(const std::string& chainPath, const RenderSettings& settings) {
    return load(effect::ChainSource::file(chainPath), settings);
  }
  // The same in two steps, for callers that compare the expansion with the running chain first
  // (hot reload: effect::sameStructure, then updateUniforms instead of a prepare), or that read
  // the chain first (its scene decides the expansion).
  [[nodiscard]] static Result<effect::ExpandedChain> expand(const effect::ChainSource& source,
                                                            const RenderSettings& settings);
  [[nodiscard]] static Result<effect::ExpandedChain> expand(effect::Chain chain,
                                                            const RenderSettings& settings);
  // `chainPath` names the chain in the error for a missing input image.
  [[nodiscard]] Status load(effect::ExpandedChain chain, const std::string& chainPath,
                            const RenderSettings& settings);
  // Only parameter values changed: `chain` has the running chain's structure
  // (effect::sameStructure). Refreshes the uniforms; nothing is allocated or compiled.
  void updateUniforms(effect::ExpandedChain chain);

  void renderFrame(double time, double deltaTime);

  [[nodiscard]] int width() const { return plan().width; }
  [[nodiscard]] int height() const { return plan().height; }
  // The running plan: the executor's, which holds the only copy.
  [[nodiscard]] const graph::Plan& plan() const { return executor_.plan(); }
  [[nodiscard]] const effect::ExpandedChain& chain() const { return chain_; }
  [[nodiscard]] const std::vector<effect::Warning>& warnings() const { return chain_.warnings; }
  [[nodiscard]] Executor& executor() { return executor_; }
  // The inputs of the last frame rendered: its time and the camera the effects saw (the viewer
  // linearises scene.depth with it).
  [[nodiscard]] const FrameInputs& lastFrame() const { return frame_; }
  // The running chain's source files (an input image, a scene's files); none before a load.
  [[nodiscard]] std::vector<std::string> sourceFiles() const;

 private:
  Executor executor_;
  effect::ExpandedChain chain_;
  FrameInputs frame_;
  SceneSource* source_ = nullptr;       // gives the running plan scene.color
  std::unique_ptr<ImageSource> image_;  // source_ when it is an input image read here
};

}  // namespace fx::gl
