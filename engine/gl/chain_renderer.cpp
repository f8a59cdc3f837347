#include "engine/gl/chain_renderer.h"

#include "engine/core/image_resize.h"
#include "engine/effect/chain_expand.h"
#include "engine/effect/library.h"

namespace fx::gl {

Status ChainRenderer::load(const std::string& chainPath, const RenderSettings& settings) {
  effect::ExpandOptions options;
  options.fp32 = settings.fp32;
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
  if (!chain) return chain.errors();

  Result<Image> image = settings.inputImage;
  if (settings.inputImage.rgba.empty()) {
    const std::string inputPath = !settings.input.empty() ? settings.input : chain->inputImage;
    if (inputPath.empty())
      return makeError({chainPath, 0, 0},
                       "no input image: pass --input or set \"input\" in the chain (scenes "
                       "arrive with the scene issue)");
    image = loadImage(inputPath, ColorSpace::srgb_to_linear);
    if (!image) return image.errors();
  }

  graph::CompileOptions compileOptions;
  compileOptions.viewportWidth = settings.width > 0 ? settings.width : image->width;
  compileOptions.viewportHeight = settings.height > 0 ? settings.height : image->height;
  auto plan = graph::compile(chain->graph, compileOptions);
  if (!plan) return plan.errors();

  const graph::Format inputFormat = settings.fp32 ? graph::Format::rgba32f : graph::Format::rgba16f;
  Image input = std::move(image.value());
  if (input.width != plan->width || input.height != plan->height)
    input = resizeBilinear(input, plan->width, plan->height);
  executor_.setImportImage(graph::kSceneColor, input, inputFormat);

  ExecutorOptions execOptions;
  execOptions.force = settings.mode;
  execOptions.timers = settings.timers;
  if (Status st = executor_.prepare(plan.value(), chain.value(), execOptions); !st) return st;
  chain_ = std::move(chain.value());
  plan_ = std::move(plan.value());
  return Ok{};
}

void ChainRenderer::renderFrame(double time, double deltaTime) {
  frame_.time = time;
  frame_.deltaTime = deltaTime;
  executor_.runFrame(frame_);
}

}  // namespace fx::gl
