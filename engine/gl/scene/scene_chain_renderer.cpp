#include "engine/gl/scene/scene_chain_renderer.h"

#include <algorithm>
#include <filesystem>

namespace fx::gl {

std::string SceneChainRenderer::wantedScene(const effect::Chain& chain) const {
  if (!settings_.scene.empty()) return settings_.scene;
  const bool imageGiven =
      !settings_.render.input.empty() || !settings_.render.inputImage.rgba.empty();
  if (imageGiven) return "";
  return !chain.scene.empty() ? chain.scene : chain.input.empty() ? defaultScenePath() : "";
}

std::string defaultScenePath() {
  const std::string rel = "assets/scenes/default.gltf";
  if (std::filesystem::is_regular_file(rel)) return rel;
#ifdef FXGRAPH_SOURCE_DIR
  if (std::filesystem::is_regular_file(std::string(FXGRAPH_SOURCE_DIR) + "/" + rel))
    return std::string(FXGRAPH_SOURCE_DIR) + "/" + rel;
#endif
  return "";
}

Status SceneChainRenderer::load(const effect::ChainSource& source,
                                const SceneRenderSettings& settings) {
  source_ = source;
  settings_ = settings;
  auto chain = effect::readChain(source_);
  if (!chain) return chain.errors();
  return load(std::move(chain.value()));
}

Status SceneChainRenderer::loadScene(const std::string& path, std::unique_ptr<scene::Scene>* scene,
                                     std::unique_ptr<SceneRenderer>* renderer) {
  sceneFiles_ = gltfFiles(path);
  auto loaded = scene::loadGltf(path);
  if (!loaded) return loaded.errors();
  *scene = std::make_unique<scene::Scene>(std::move(loaded.value()));
  auto created = SceneRenderer::create(**scene, settings_.renderer);
  if (!created) return created.errors();
  *renderer = std::move(created.value());
  return Ok{};
}

Status SceneChainRenderer::load(effect::Chain chain) {
  // The scene renders scene.color when there is one; else ChainRenderer reads the input image.
  const std::string path = wantedScene(chain);
  std::unique_ptr<scene::Scene> scene;
  std::unique_ptr<SceneRenderer> renderer;
  sceneFiles_.clear();
  if (!path.empty())
    if (Status st = loadScene(path, &scene, &renderer); !st) return st;
  RenderSettings settings = settings_.render;
  settings.scene = renderer.get();
  // The scene's masks decide the expansion.
  auto expanded = ChainRenderer::expand(std::move(chain), settings);
  if (!expanded) return expanded.errors();
  if (Status st = chain_.load(std::move(expanded.value()), source_.path(), settings); !st)
    return st;
  // The executor now runs the new renderer: the old one may go.
  renderer_ = std::move(renderer);
  scene_ = std::move(scene);
  scenePath_ = path;
  chainSettings_ = settings;
  return Ok{};
}

Status SceneChainRenderer::reload(const ReloadRequest& request, bool* uniformsOnly) {
  *uniformsOnly = false;
  auto chain = effect::readChain(source_);
  if (!chain) return chain.errors();
  const std::string wanted = wantedScene(chain.value());
  const bool sceneChanged = request.touches(sceneFiles_) ||
                            (wanted.empty() ? !scenePath_.empty() || renderer_
                                            : !renderer_ || FileWatcher::normalize(wanted) !=
                                                                FileWatcher::normalize(scenePath_));
  const bool running = !chain_.plan().passes.empty();
  if (sceneChanged || !running) return load(std::move(chain.value()));
  auto expanded = ChainRenderer::expand(std::move(chain.value()), chainSettings_);
  if (!expanded) return expanded.errors();
  // A changed input image is read by a full load only.
  return reloadChain(chain_, std::move(expanded.value()), source_.path(), chainSettings_,
                     !request.texturesChanged && !request.touches(chain_.sourceFiles()),
                     uniformsOnly);
}

std::vector<std::string> SceneChainRenderer::extraFiles() const {
  std::vector<std::string> files = sceneFiles_;
  files.push_back(source_.path());
  for (const std::string& f : chain_.sourceFiles())
    if (std::find(files.begin(), files.end(), FileWatcher::normalize(f)) == files.end())
      files.push_back(f);
  return files;
}

ExecutorOptions SceneChainRenderer::executorOptions() const {
  return executorOptionsFor(chainSettings_);
}

}  // namespace fx::gl
