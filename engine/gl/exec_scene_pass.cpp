// ScenePass and MaskPass: the passes that draw geometry rather than run an effect shader.
#include <glad/gl.h>

#include <algorithm>

#include "engine/core/error_ids.h"
#include "engine/gl/exec_pass.h"
#include "engine/gl/executor.h"

namespace fx::gl {
Result<ScenePass> prepareScenePass(PrepareContext& c, const graph::PlanPass& pass, PassInfo& info) {
  const graph::Plan& plan = c.plan;
  ScenePass p;
  // The plan gives the scene pass no mode (it runs no effect shader); it draws geometry.
  info.mode = effect::PassMode::fragment;
  info.modeReason = "scene geometry";
  const char* buffers[4] = {graph::kSceneColor, graph::kSceneDepth, graph::kSceneVelocity,
                            graph::kSceneNormal};
  auto isRead = [&](const std::string& name) {
    return std::find(plan.sceneBuffers.begin(), plan.sceneBuffers.end(), name) !=
           plan.sceneBuffers.end();
  };
  // scene.color always; the other buffers only when a live pass reads them.
  for (int r : pass.writes)
    for (int b = 0; b < 4; ++b)
      if (plan.resources[size_t(r)].name == buffers[b] && (b == 0 || isRead(buffers[b]))) {
        p.buffers[b] = graph::ResourceId{r};
        info.bytesWritten += texelBytes(plan.resources[size_t(r)]);
      }
  if (!p.buffers[0].valid())
    return makeError(ErrorId::exec_scene_pass_no_color, pass.loc,
                     "scene pass '" + pass.name + "' does not write scene.color");
  const graph::PlanResource& color = plan.resources[size_t(p.buffers[0].index)];
  p.width = info.width = color.width;
  p.height = info.height = color.height;
  const ScenePassSetup setup{p.width, p.height, p.buffers[1].valid(), p.buffers[2].valid(),
                             p.buffers[3].valid()};
  if (Status st = c.scene->prepare(setup); !st) return st.errors();
  return p;
}

void ScenePass::run(const FrameContext& f) const {
  auto target = [&](int b) { return buffers[b].valid() ? f.textures.texture(buffers[b]) : 0u; };
  f.scene->render(f.inputs, {width, height, target(0), target(1), target(2), target(3)});
}

Result<MaskPass> prepareMaskPass(PrepareContext& c, const graph::PlanPass& pass, PassInfo& info) {
  if (c.chain.stencilMasks.empty())
    return makeError(ErrorId::exec_mask_pass_no_mask, pass.loc,
                     "mask pass '" + pass.name + "' draws no mask");
  if (!c.scene)
    return makeError(ErrorId::exec_masks_need_scene, pass.loc,
                     "the masks of this chain need a scene: pass --scene or set "
                     "\"scene\" in the chain");
  // The mask pass reads scene.depth (a depth format) and writes the depth-stencil texture.
  const auto format = [&](int r) { return c.plan.resources[size_t(r)].format; };
  if (pass.reads.size() != 1 || pass.writes.size() != 1 ||
      format(pass.reads[0]) != graph::Format::depth32f ||
      format(pass.writes[0]) != graph::Format::depth24_stencil8)
    return makeError(ErrorId::exec_mask_pass_shape, pass.loc,
                     "mask pass '" + pass.name + "' must read scene.depth and write one stencil");
  MaskPass p;
  p.sceneDepth = graph::ResourceId{pass.reads[0]};
  p.stencil = graph::ResourceId{pass.writes[0]};
  const graph::PlanResource& st = c.plan.resources[size_t(p.stencil.index)];
  p.width = info.width = st.width;
  p.height = info.height = st.height;
  info.bytesWritten = texelBytes(st);
  if (Status s = c.masks.init(); !s) return s.errors();
  return p;
}

// The masks' triangles are this frame's, evaluated once with the regions' bounds.
void MaskPass::run(const FrameContext& f) const {
  f.masks.clear(fbo);
  const uint32_t depth = f.textures.texture(sceneDepth);
  const std::vector<std::vector<float>>& xyz = f.regions.stencilXyz;
  for (size_t i = 0; i < xyz.size(); ++i)
    f.masks.draw(fbo, width, height, xyz[i], f.inputs.viewProj, depth, int(i) + 1);
}

}  // namespace fx::gl
