#include "engine/gl/scene/scene_chain_renderer.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/effect/chain_file.h"

namespace fx::gl {
namespace {

// glTF URIs are percent-encoded (a space is %20).
std::string decodeUri(const std::string& uri) {
  std::string out;
  for (size_t k = 0; k < uri.size(); ++k) {
    if (uri[k] == '%' && k + 2 < uri.size() && std::isxdigit(uint8_t(uri[k + 1])) &&
        std::isxdigit(uint8_t(uri[k + 2]))) {
      out += char(std::stoi(uri.substr(k + 1, 2), nullptr, 16));
      k += 2;
    } else {
      out += uri[k];
    }
  }
  return out;
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

}  // namespace

std::vector<std::string> gltfFiles(const std::string& path) {
  std::vector<std::string> files = {FileWatcher::normalize(path)};
  std::ifstream in(path, std::ios::binary);
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return files;  // .glb, or broken: the file alone
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  for (const char* key : {"buffers", "images"}) {
    auto list = doc.find(key);
    if (list == doc.end() || !list->is_array()) continue;
    for (const nlohmann::json& item : *list) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      const std::string file = FileWatcher::normalize((dir / decodeUri(uri)).string());
      if (!contains(files, file)) files.push_back(file);
    }
  }
  return files;
}

std::string SceneChainRenderer::wantedScene() const {
  if (!settings_.scene.empty()) return settings_.scene;
  const bool imageGiven =
      !settings_.render.input.empty() || !settings_.render.inputImage.rgba.empty();
  if (imageGiven) return "";
  // Only the chain's "scene" is wanted here; its errors come from ChainRenderer::load.
  if (auto chain = effect::loadChainFile(chainPath_))
    return !chain->scene.empty() ? chain->scene : chain->input.empty() ? defaultScenePath() : "";
  return "";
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

Status SceneChainRenderer::load(const std::string& chainPath, const SceneRenderSettings& settings) {
  chainPath_ = chainPath;
  settings_ = settings;
  const std::string path = wantedScene();
  if (path.empty()) {
    RenderSettings plain = settings.render;
    plain.scene = nullptr;
    sceneFiles_.clear();
    if (Status st = chain_.load(chainPath, plain); !st) return st;
    renderer_.reset();
    scene_.reset();
    scenePath_.clear();
    chainSettings_ = plain;
    return Ok{};
  }

  sceneFiles_ = gltfFiles(path);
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
  chainSettings_ = withScene;
  return Ok{};
}

Status SceneChainRenderer::reload(const ReloadRequest& request, bool* uniformsOnly) {
  *uniformsOnly = false;
  const std::string wanted = wantedScene();
  const bool sceneChanged =
      std::any_of(request.changed.begin(), request.changed.end(),
                  [&](const std::string& f) { return contains(sceneFiles_, f); }) ||
      (wanted.empty()
           ? !scenePath_.empty() || renderer_
           : !renderer_ || FileWatcher::normalize(wanted) != FileWatcher::normalize(scenePath_));
  const bool running = !chain_.plan().passes.empty();
  if (sceneChanged || !running) return load(chainPath_, settings_);
  // An input image is read by a full load only.
  bool inputChanged = false;
  if (!renderer_ && chainSettings_.inputImage.rgba.empty()) {
    const std::string input =
        !chainSettings_.input.empty() ? chainSettings_.input : chain_.chain().inputImage;
    inputChanged = !input.empty() && contains(request.changed, FileWatcher::normalize(input));
  }
  return reloadChain(chain_, chainPath_, chainSettings_, !request.texturesChanged && !inputChanged,
                     uniformsOnly);
}

std::vector<std::string> SceneChainRenderer::extraFiles() const {
  std::vector<std::string> files = sceneFiles_;
  files.push_back(chainPath_);
  if (!renderer_ && chainSettings_.inputImage.rgba.empty()) {
    const std::string input =
        !chainSettings_.input.empty() ? chainSettings_.input : chain_.chain().inputImage;
    if (!input.empty()) files.push_back(input);
  }
  return files;
}

ExecutorOptions SceneChainRenderer::executorOptions() const {
  return executorOptionsFor(chainSettings_);
}

}  // namespace fx::gl
