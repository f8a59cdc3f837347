// A chain rendered on a glTF scene: `fxgraph render CHAIN [--scene FILE] [--camera N]`. The scene
// is --scene, else the chain's "scene"; with neither (or with an explicit --input image) it is
// ChainRenderer's input-image path unchanged. A failed (re)load keeps the last good state.
#pragma once

#include <memory>
#include <string>

#include "engine/gl/chain_renderer.h"
#include "engine/gl/scene/scene_renderer.h"
#include "engine/scene/scene.h"

namespace fx::gl {

struct SceneRenderSettings {
  RenderSettings render;  // size (default: 1280 wide at the camera's aspect), mode, precision
  std::string scene;      // glTF file; "" uses the chain's "scene"
  SceneRendererOptions renderer;
};

class SceneChainRenderer {
 public:
  [[nodiscard]] Status load(const std::string& chainPath, const SceneRenderSettings& settings);
  void renderFrame(double time, double deltaTime) { chain_.renderFrame(time, deltaTime); }

  [[nodiscard]] ChainRenderer& chain() { return chain_; }
  [[nodiscard]] Executor& executor() { return chain_.executor(); }
  [[nodiscard]] int width() const { return chain_.width(); }
  [[nodiscard]] int height() const { return chain_.height(); }
  [[nodiscard]] const graph::Plan& plan() const { return chain_.plan(); }
  [[nodiscard]] const std::vector<effect::Warning>& warnings() const { return chain_.warnings(); }
  // Null on the input-image path.
  [[nodiscard]] const scene::Scene* scene() const { return scene_.get(); }
  [[nodiscard]] SceneRenderer* sceneRenderer() { return renderer_.get(); }
  // The scene file in use ("" on the input-image path).
  [[nodiscard]] const std::string& scenePath() const { return scenePath_; }

 private:
  ChainRenderer chain_;
  std::unique_ptr<scene::Scene> scene_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::string scenePath_;
};

}  // namespace fx::gl
