// A chain rendered on a glTF scene: `fxgraph render CHAIN [--scene FILE] [--camera N]`. The scene
// is --scene, else the chain's "scene", else (without the chain's "input") the default scene;
// with an explicit --input image, or a chain "input" and no scene, the chain renders on that
// image (ChainRenderer's own source). The chain is a file or one held in memory (the viewer's
// edited model); it is read once per (re)load. A failed (re)load keeps the last good state.
// As a ReloadTarget (hot_reload.h) it reloads the scene when one of its files changed, else
// only the chain on the loaded scene.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/effect/chain_load.h"
#include "engine/gl/chain_renderer.h"
#include "engine/gl/hot_reload.h"
#include "engine/gl/scene/gltf_files.h"
#include "engine/gl/scene/scene_renderer.h"
#include "engine/scene/scene.h"

namespace fx::gl {

// The scene of a chain with neither "scene" nor "input": assets/scenes/default.gltf in the
// working directory, else in the source tree; "" when neither exists.
[[nodiscard]] std::string defaultScenePath();

struct SceneRenderSettings {
  RenderSettings render;  // size (default: 1920 wide at the camera's aspect), mode, precision
  std::string scene;      // glTF file; "" uses the chain's "scene"
  SceneRendererOptions renderer;
};

class SceneChainRenderer : public ReloadTarget {
 public:
  // Remembers `source` and `settings` for reload(), also when it fails.
  [[nodiscard]] Status load(const effect::ChainSource& source, const SceneRenderSettings& settings);
  [[nodiscard]] Status load(const std::string& chainPath, const SceneRenderSettings& settings) {
    return load(effect::ChainSource::file(chainPath), settings);
  }
  // The chain the next reload() reads, with the same settings: an edit held in memory.
  void setSource(effect::ChainSource source) { source_ = std::move(source); }
  void renderFrame(double time, double deltaTime) { chain_.renderFrame(time, deltaTime); }

  // ReloadTarget, with the last load()'s source and settings. The scene loads again when one of
  // sceneFiles() changed, when the chain now names another scene, or when none is loaded yet;
  // otherwise the chain reloads on the running scene (uniforms only when that is all that
  // changed, and no input image changed).
  [[nodiscard]] ChainRenderer& chainRenderer() override { return chain_; }
  [[nodiscard]] Status reload(const ReloadRequest& request, bool* uniformsOnly) override;
  // The chain's path, the scene's files (those of the last scene tried) and the input image.
  [[nodiscard]] std::vector<std::string> extraFiles() const override;
  [[nodiscard]] ExecutorOptions executorOptions() const override;

  [[nodiscard]] ChainRenderer& chain() { return chain_; }
  [[nodiscard]] Executor& executor() { return chain_.executor(); }
  [[nodiscard]] const FrameInputs& lastFrame() const { return chain_.lastFrame(); }
  [[nodiscard]] int width() const { return chain_.width(); }
  [[nodiscard]] int height() const { return chain_.height(); }
  [[nodiscard]] const graph::Plan& plan() const { return chain_.plan(); }
  [[nodiscard]] const std::vector<effect::Warning>& warnings() const { return chain_.warnings(); }
  // Null on the input-image path.
  [[nodiscard]] const scene::Scene* scene() const { return scene_.get(); }
  [[nodiscard]] SceneRenderer* sceneRenderer() { return renderer_.get(); }
  // The scene file in use ("" on the input-image path).
  [[nodiscard]] const std::string& scenePath() const { return scenePath_; }
  // The files the scene is made of: the glTF and the external buffers and images it names
  // (normalised). Those of the last scene tried, so that a scene broken at start is watched.
  [[nodiscard]] const std::vector<std::string>& sceneFiles() const { return sceneFiles_; }
  // The scene `chain` renders on under the last load's settings; "" for none (an input image).
  [[nodiscard]] std::string wantedScene(const effect::Chain& chain) const;

 private:
  [[nodiscard]] Status load(effect::Chain chain);
  // The glTF at `path` and its renderer; sceneFiles_ are its files, also when it fails.
  [[nodiscard]] Status loadScene(const std::string& path, std::unique_ptr<scene::Scene>* scene,
                                 std::unique_ptr<SceneRenderer>* renderer);

  ChainRenderer chain_;
  std::unique_ptr<scene::Scene> scene_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::string scenePath_;
  effect::ChainSource source_;
  SceneRenderSettings settings_;
  RenderSettings chainSettings_;  // what the running chain was loaded with
  std::vector<std::string> sceneFiles_;
};

}  // namespace fx::gl
