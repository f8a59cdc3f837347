#include "tools/fxgraph/plan_input.h"

#include <cstdio>
#include <glm/gtc/type_ptr.hpp>

#include "engine/effect/library.h"
#include "engine/effect/region_bounds.h"
#include "engine/scene/scene_camera.h"
#include "tools/fxgraph/command.h"

namespace fx::cli {
namespace {

std::string countOf(size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

bool namedAsChain(const std::string& path) {
  const std::string suffix = ".chain.json";
  return path.size() >= suffix.size() &&
         path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
}

InputKind detectInputKind(const json::Document& doc) {
  if (namedAsChain(doc.file())) return InputKind::chain;
  const json::Node root = doc.root();
  if (root.find("effects") && !root.find("passes")) return InputKind::chain;
  return InputKind::graph;
}

Result<ChainInput> loadChainInput(const effect::ChainSource& source,
                                  const std::string& sceneOverride, bool fuse, bool tile,
                                  bool levels) {
  auto chain = effect::readChain(source);
  if (!chain) return chain.errors();
  ChainInput in;
  effect::ExpandOptions options;
  options.fuse = fuse;
  options.tile = tile;
  options.levels = levels;
  const std::string scenePath = !sceneOverride.empty() ? sceneOverride : chain->scene;
  if (!scenePath.empty()) {
    auto scene = scene::loadGltf(scenePath);
    if (!scene) return scene.errors();
    in.scene = std::make_unique<scene::Scene>(std::move(scene.value()));
    options.scenePass = true;
    for (const scene::Mask& m : in.scene->masks) options.masks.push_back(m.name);
  }
  auto expanded =
      effect::resolveAndExpand(std::move(chain.value()), effect::defaultEffectPath(), options);
  if (!expanded) return expanded.errors();
  in.chain = std::move(expanded.value());
  return in;
}

Result<std::vector<std::string>> sceneMaskNames(const std::string& path) {
  auto scene = scene::loadGltf(path);
  if (!scene) return scene.errors();
  std::vector<std::string> names;
  for (const scene::Mask& m : scene->masks) names.push_back(m.name);
  return names;
}

int printReport(const effect::ChainReport& report, const std::string& what) {
  for (const effect::Warning& w : report.warnings) std::fprintf(stderr, "%s\n", w.str().c_str());
  std::fputs(formatErrors(report.errors).c_str(), stderr);
  for (const std::string& n : report.notes) std::fprintf(stderr, "%s\n", n.c_str());
  std::fprintf(stderr, "%s: %s, %s\n", what.c_str(), countOf(report.errors.size(), "error").c_str(),
               countOf(report.warnings.size(), "warning").c_str());
  return report.errors.empty() ? kOk : kBadInput;
}

std::function<std::string(const effect::Chain&)> planScene(std::string sceneOverride) {
  return [override = std::move(sceneOverride)](const effect::Chain& chain) {
    return !override.empty() ? override : chain.scene;
  };
}

int reportChainFailure(const effect::ChainSource& source,
                       const std::function<std::string(const effect::Chain&)>& scenePath,
                       const Errors& first) {
  effect::ChainCheckOptions options;
  options.scenePath = scenePath;
  options.sceneMasks = sceneMaskNames;
  effect::ChainReport report = effect::checkChain(source, effect::defaultEffectPath(), options);
  report.add(first);
  printReport(report, source.path());
  return kBadInput;
}

void defaultSceneSize(const ChainInput& input, int camera, int* width, int* height) {
  if (!input.scene) return;
  auto cam = scene::pickCamera(*input.scene, camera);
  *width = scene::kDefaultViewportWidth;
  *height =
      scene::viewportHeight(*width, cam ? scene::preferredAspect(*cam.value()) : 16.0f / 9.0f);
}

Status annotateBounds(graph::Plan& plan, const ChainInput& input, int camera, double time) {
  if (input.chain.regions.empty()) return Ok{};
  glm::mat4 viewProj(1.0f);
  scene::FrameTransforms frame;
  if (input.scene) {
    auto cam = scene::pickCamera(*input.scene, camera);
    if (!cam) return cam.errors();
    frame = scene::evaluate(*input.scene, time);
    viewProj = scene::viewAt(*cam.value(), frame, float(plan.width) / float(plan.height)).viewProj;
  }
  const effect::SceneMaskTriangles sceneMasks = [&](const std::string& name,
                                                    std::vector<float>* xyz) {
    if (!input.scene) return;
    for (const scene::Mask& m : input.scene->masks)
      if (m.name == name)
        for (const glm::vec3& v : scene::maskTriangles(*input.scene, m, frame))
          xyz->insert(xyz->end(), {v.x, v.y, v.z});
  };
  std::vector<std::vector<float>> masks;
  std::vector<PixelRect> rects;
  std::vector<float> scratch;
  effect::evaluateRegions(input.chain.regions, input.chain.stencilMasks, input.chain.chainMasks,
                          sceneMasks, glm::value_ptr(viewProj), plan.width, plan.height, &masks,
                          &rects, &scratch);
  effect::annotateBounds(plan, input.chain, rects);
  return Ok{};
}

}  // namespace fx::cli
