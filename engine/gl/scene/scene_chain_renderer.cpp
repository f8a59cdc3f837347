#include "engine/gl/scene/scene_chain_renderer.h"

#include "engine/effect/chain_file.h"

namespace fx::gl {

Status SceneChainRenderer::load(const std::string& chainPath, const SceneRenderSettings& settings) {
  std::string path = settings.scene;
  const bool imageGiven =
      !settings.render.input.empty() || !settings.render.inputImage.rgba.empty();
  if (path.empty() && !imageGiven) {
    // Only the chain's "scene" is wanted here; its errors come from ChainRenderer::load below.
    if (auto chain = effect::loadChainFile(chainPath)) path = chain->scene;
  }
  if (path.empty()) {
    RenderSettings plain = settings.render;
    plain.scene = nullptr;
    if (Status st = chain_.load(chainPath, plain); !st) return st;
    renderer_.reset();
    scene_.reset();
    scenePath_.clear();
    return Ok{};
  }

  auto loaded = scene::loadGltf(path);
  if (!loaded) return loaded.errors();
  auto scene = std::make_unique<scene::Scene>(std::move(loaded.value()));
  auto renderer = SceneRenderer::create(*scene, settings.renderer);
  if (!renderer) return renderer.errors();
  RenderSettings withScene = settings.render;
  withScene.scene = renderer->get();
  withScene.sceneAspect = preferredAspect(renderer.value()->camera());
  if (Status st = chain_.load(chainPath, withScene); !st) return st;
  // The executor now runs the new renderer: the old one may go.
  renderer_ = std::move(renderer.value());
  scene_ = std::move(scene);
  scenePath_ = path;
  return Ok{};
}

}  // namespace fx::gl
