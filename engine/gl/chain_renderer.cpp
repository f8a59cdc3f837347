#include "engine/gl/chain_renderer.h"

#include <algorithm>

#include "engine/core/image_resize.h"
#include "engine/effect/chain_expand.h"
#include "engine/effect/library.h"

namespace fx::gl {

Result<effect::ExpandedChain> ChainRenderer::expand(const std::string& chainPath,
                                                    const RenderSettings& settings) {
  effect::ExpandOptions options;
  options.fp32 = settings.fp32;
  options.scenePass = settings.scene != nullptr;
  if (settings.scene) options.masks = settings.scene->maskNames();
  const std::vector<std::string> path =
      settings.searchPath.empty() ? effect::defaultEffectPath() : settings.searchPath;
  Result<effect::ExpandedChain> chain = effect::ExpandedChain{};
  if (settings.copyOnly) {
    // A chain without effects expands to its `present` pass alone: scene.color -> output.
    effect::Chain copy;
    copy.file = chainPath;
    copy.outputFormat = settings.fp32 ? graph::Format::rgba32f : graph::Format::rgba16f;
    effect::EffectLibrary none({});
    chain = effect::expandChain(copy, none, options);
  } else {
    chain = effect::loadAndExpandChain(chainPath, path, options);
  }
  return chain;
}

Status ChainRenderer::load(const std::string& chainPath, const RenderSettings& settings) {
  Result<effect::ExpandedChain> chain = expand(chainPath, settings);
  if (!chain) return chain.errors();
  return load(std::move(chain.value()), chainPath, settings);
}

Status ChainRenderer::load(effect::ExpandedChain chain, const std::string& chainPath,
                           const RenderSettings& settings) {
  if (settings.scene) return loadScene(std::move(chain), settings);

  Result<Image> image = settings.inputImage;
  if (settings.inputImage.rgba.empty()) {
    const std::string inputPath = !settings.input.empty() ? settings.input : chain.inputImage;
    if (inputPath.empty())
      return makeError({chainPath, 0, 0},
                       "no scene and no input image: pass --scene or --input, or set "
                       "\"scene\" or \"input\" in the chain");
    image = loadImage(inputPath, ColorSpace::srgb_to_linear);
    if (!image) return image.errors();
  }

  graph::CompileOptions compileOptions;
  compileOptions.viewportWidth = settings.width > 0 ? settings.width : image->width;
  compileOptions.viewportHeight = settings.height > 0 ? settings.height : image->height;
  auto plan = graph::compile(chain.graph, compileOptions);
  if (!plan) return plan.errors();

  const graph::Format inputFormat = settings.fp32 ? graph::Format::rgba32f : graph::Format::rgba16f;
  Image input = std::move(image.value());
  if (input.width != plan->width || input.height != plan->height)
    input = resizeBilinear(input, plan->width, plan->height);
  executor_.setImportImage(graph::kSceneColor, input, inputFormat);
  executor_.setSceneRenderer(nullptr);
  return finish(std::move(chain), std::move(plan.value()), settings, nullptr);
}

Status ChainRenderer::loadScene(effect::ExpandedChain chain, const RenderSettings& settings) {
  graph::CompileOptions compileOptions;
  compileOptions.viewportWidth = settings.width > 0 ? settings.width : kSceneDefaultWidth;
  compileOptions.viewportHeight = settings.height > 0
                                      ? settings.height
                                      : std::max(1, int(float(compileOptions.viewportWidth) /
                                                            std::max(settings.sceneAspect, 1e-3f) +
                                                        0.5f));
  auto plan = graph::compile(chain.graph, compileOptions);
  if (!plan) return plan.errors();
  // The scene renders into the executor's own scene.color, not an earlier input image.
  executor_.setImport(graph::kSceneColor, 0);
  executor_.setSceneRenderer(settings.scene);
  return finish(std::move(chain), std::move(plan.value()), settings, settings.scene);
}

Status ChainRenderer::finish(effect::ExpandedChain chain, graph::Plan plan,
                             const RenderSettings& settings, ScenePassRenderer* scene) {
  if (Status st = executor_.prepare(plan, chain, executorOptionsFor(settings)); !st) {
    executor_.setSceneRenderer(scene_);  // the running plan keeps its own
    return st;
  }
  chain_ = std::move(chain);
  plan_ = std::move(plan);
  scene_ = scene;
  return Ok{};
}

void ChainRenderer::updateUniforms(effect::ExpandedChain chain) {
  executor_.updateUniforms(chain);
  chain_ = std::move(chain);
}

void ChainRenderer::renderFrame(double time, double deltaTime) {
  frame_.time = time;
  frame_.deltaTime = deltaTime;
  if (scene_) scene_->fillCamera(frame_, plan_.width, plan_.height);
  executor_.runFrame(frame_);
}

}  // namespace fx::gl
