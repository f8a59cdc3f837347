#include "tools/fxgraph/plan_input.h"

#include <glm/gtc/type_ptr.hpp>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/library.h"
#include "engine/effect/region_bounds.h"
#include "engine/gl/chain_renderer.h"
#include "engine/gl/scene/scene_camera.h"
#include "engine/graph/graph_file.h"

namespace fx::cli {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

InputKind detectInputKind(const json::Document& doc) {
  if (endsWith(doc.file(), ".chain.json")) return InputKind::chain;
  const json::Node root = doc.root();
  if (root.find("effects") && !root.find("passes")) return InputKind::chain;
  return InputKind::graph;
}

Result<ChainInput> loadChainInput(const std::string& path, const std::string& sceneOverride) {
  auto file = effect::loadChainFile(path);
  if (!file) return file.errors();
  ChainInput in;
  effect::ExpandOptions options;
  const std::string scenePath = !sceneOverride.empty() ? sceneOverride : file->scene;
  if (!scenePath.empty()) {
    auto scene = scene::loadGltf(scenePath);
    if (!scene) return scene.errors();
    in.scene = std::make_unique<scene::Scene>(std::move(scene.value()));
    options.scenePass = true;
    for (const scene::Mask& m : in.scene->masks) options.masks.push_back(m.name);
  }
  auto chain = effect::loadAndExpandChain(path, effect::defaultEffectPath(), options);
  if (!chain) return chain.errors();
  in.chain = std::move(chain.value());
  return in;
}

void defaultSceneSize(const ChainInput& input, int camera, int* width, int* height) {
  if (!input.scene) return;
  auto cam = gl::pickCamera(*input.scene, camera);
  const float aspect = cam ? gl::preferredAspect(*cam.value()) : 16.0f / 9.0f;
  *width = gl::kSceneDefaultWidth;
  *height = std::max(1, int(float(*width) / std::max(aspect, 1e-3f) + 0.5f));
}

Status annotateBounds(graph::Plan& plan, const ChainInput& input, int camera, double time) {
  if (input.chain.regions.empty()) return Ok{};
  glm::mat4 viewProj(1.0f);
  scene::FrameTransforms frame;
  if (input.scene) {
    auto cam = gl::pickCamera(*input.scene, camera);
    if (!cam) return cam.errors();
    frame = scene::evaluate(*input.scene, time);
    viewProj = gl::viewAt(*cam.value(), frame, float(plan.width) / float(plan.height)).viewProj;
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
  effect::stencilGeometry(input.chain.stencilMasks, input.chain.chainMasks, sceneMasks, &masks);
  effect::regionRects(input.chain.regions, masks, glm::value_ptr(viewProj), plan.width, plan.height,
                      &rects, &scratch);
  effect::annotateBounds(plan, input.chain, rects);
  return Ok{};
}

Result<graph::Graph> loadGraphInput(const std::string& path) {
  Result<json::Document> doc = json::Document::load(path);
  if (!doc) return doc.errors();
  switch (detectInputKind(doc.value())) {
    case InputKind::graph: return graph::graphFromDocument(doc.value());
    case InputKind::chain: {
      auto in = loadChainInput(path);
      if (!in) return in.errors();
      return std::move(in->chain.graph);
    }
  }
  return doc->root().error("unrecognised input file");
}

}  // namespace fx::cli
