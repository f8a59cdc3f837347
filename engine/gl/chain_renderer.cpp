#include "engine/gl/chain_renderer.h"
#include "engine/core/error_ids.h"

#include "engine/effect/library.h"
#include "engine/gl/scene_reads.h"

namespace fx::gl {
namespace {

// The input image of a chain without a scene: pixels given in memory, else the settings' file,
// else the chain's "input".
Result<std::unique_ptr<ImageSource>> inputImage(const RenderSettings& settings,
                                                const effect::ExpandedChain& chain,
                                                const std::string& chainPath) {
  const graph::Format format =
      settings.expand.fp32 ? graph::Format::rgba32f : graph::Format::rgba16f;
  if (!settings.inputImage.rgba.empty())
    return std::make_unique<ImageSource>(settings.inputImage, "", format);
  const std::string path = !settings.input.empty() ? settings.input : chain.inputImage;
  if (path.empty())
    return makeError(ErrorId::exec_no_input, {chainPath, 0, 0},
                     "no scene and no input image: pass --scene or --input, or set "
                     "\"scene\" or \"input\" in the chain");
  // A render size given with both sides is the size the image is resampled to at every prepare,
  // so it is resampled as it is decoded: a large file never becomes floats at its own size.
  return ImageSource::load(path, format, {settings.width, settings.height});
}

}  // namespace

Result<effect::ExpandedChain> ChainRenderer::expand(effect::Chain chain,
                                                    const RenderSettings& settings) {
  effect::ExpandOptions options = settings.expand;
  options.scenePass = false;
  options.masks.clear();
  if (ScenePassRenderer* pass = settings.scene ? settings.scene->scenePass() : nullptr) {
    options.scenePass = true;
    options.masks = pass->maskNames();
  }
  if (settings.copyOnly) {
    // A chain without effects expands to its `present` pass alone: scene.color -> output.
    effect::Chain copy;
    copy.file = chain.file;
    copy.outputFormat = settings.expand.fp32 ? graph::Format::rgba32f : graph::Format::rgba16f;
    effect::EffectLibrary none({});
    return effect::expandChain(copy, none, options);
  }
  return effect::resolveAndExpand(
      std::move(chain),
      settings.searchPath.empty() ? effect::defaultEffectPath() : settings.searchPath, options);
}

Result<effect::ExpandedChain> ChainRenderer::expand(const effect::ChainSource& source,
                                                    const RenderSettings& settings) {
  effect::Chain chain;
  chain.file = source.path();
  if (!settings.copyOnly) {  // the copy baseline reads no chain
    auto read = effect::readChain(source);
    if (!read) return read.errors();
    chain = std::move(read.value());
  }
  return expand(std::move(chain), settings);
}

Status ChainRenderer::load(const effect::ChainSource& source, const RenderSettings& settings) {
  Result<effect::ExpandedChain> chain = expand(source, settings);
  if (!chain) return chain.errors();
  return load(std::move(chain.value()), source.path(), settings);
}

Status ChainRenderer::load(effect::ExpandedChain chain, const std::string& chainPath,
                           const RenderSettings& settings) {
  std::unique_ptr<ImageSource> image;
  SceneSource* source = settings.scene;
  if (!source) {
    auto read = inputImage(settings, chain, chainPath);
    if (!read) return read.errors();
    image = std::move(read.value());
    source = image.get();
  }
  graph::CompileOptions compileOptions;
  compileOptions.alias = settings.alias;
  compileOptions.viewportWidth = settings.width > 0 ? settings.width : source->defaultWidth();
  compileOptions.viewportHeight =
      settings.height > 0 ? settings.height : source->defaultHeight(compileOptions.viewportWidth);
  auto plan = graph::compile(chain.graph, compileOptions);
  if (!plan) return plan.errors();
  if (!source->scenePass())
    if (Errors missing = sceneBuffersWithoutScene(plan.value()); !missing.empty()) return missing;
  source->attach(executor_, plan.value());
  if (Status st = executor_.prepare(plan.value(), chain, executorOptionsFor(settings)); !st) {
    // The running plan keeps its own scene pass.
    executor_.setSceneRenderer(source_ ? source_->scenePass() : nullptr);
    return st;
  }
  chain_ = std::move(chain);
  source_ = source;
  image_ = std::move(image);
  return Ok{};
}

void ChainRenderer::updateUniforms(effect::ExpandedChain chain) {
  executor_.updateUniforms(chain);
  chain_ = std::move(chain);
}

std::vector<std::string> ChainRenderer::sourceFiles() const {
  return source_ ? source_->files() : std::vector<std::string>{};
}

void ChainRenderer::renderFrame(double time, double deltaTime) {
  frame_.time = time;
  frame_.deltaTime = deltaTime;
  if (source_) source_->fillCamera(frame_, width(), height());
  executor_.runFrame(frame_);
}

}  // namespace fx::gl
