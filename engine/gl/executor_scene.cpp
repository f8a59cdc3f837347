// Executor: preparing the plan's scene pass, and its mask passes and masked composites
// (mask_pass.h, chain_mask.h).
#include <glad/gl.h>

#include <algorithm>

#include "engine/effect/chain_mask.h"
#include "engine/effect/region_bounds.h"
#include "engine/gl/executor.h"
#include "engine/gl/gl_format.h"

namespace fx::gl {

Status Executor::prepareScene(const graph::Plan& plan, int pass, PreparedPass& p, PassInfo& pi) {
  const graph::PlanPass& pp = plan.passes[size_t(pass)];
  p.planPass = pass;
  p.scene = true;
  pi.name = pp.name;
  pi.mode = p.mode = effect::ExecMode::fragment;
  pi.modeReason = "scene geometry";
  const char* buffers[4] = {graph::kSceneColor, graph::kSceneDepth, graph::kSceneVelocity,
                            graph::kSceneNormal};
  auto isRead = [&](const std::string& name) {
    return std::find(plan.sceneBuffers.begin(), plan.sceneBuffers.end(), name) !=
           plan.sceneBuffers.end();
  };
  // scene.color always; the other buffers only when a live pass reads them.
  for (int r : pp.writes)
    for (int b = 0; b < 4; ++b)
      if (plan.resources[size_t(r)].name == buffers[b] && (b == 0 || isRead(buffers[b]))) {
        p.sceneBuffers[b] = r;
        const graph::PlanResource& res = plan.resources[size_t(r)];
        pi.bytesWritten +=
            uint64_t(res.width) * uint64_t(res.height) * graph::bytesPerPixel(res.format);
      }
  if (p.sceneBuffers[0] < 0)
    return makeError(pp.loc, "scene pass '" + pp.name + "' does not write scene.color");
  const graph::PlanResource& color = plan.resources[size_t(p.sceneBuffers[0])];
  p.width = pi.width = color.width;
  p.height = pi.height = color.height;
  ScenePassSetup setup;
  setup.width = p.width;
  setup.height = p.height;
  setup.depth = p.sceneBuffers[1] >= 0;
  setup.velocity = p.sceneBuffers[2] >= 0;
  setup.normal = p.sceneBuffers[3] >= 0;
  return scene_->prepare(setup);
}

Status Executor::prepareMask(const graph::Plan& plan, const effect::ExpandedChain& chain, int pass,
                             PreparedPass& p, PassInfo& pi) {
  const graph::PlanPass& pp = plan.passes[size_t(pass)];
  p.planPass = pass;
  p.maskKind = 1;
  pi.name = pp.name;
  pi.mode = p.mode = effect::ExecMode::fragment;
  pi.modeReason = pp.modeReason;
  if (pp.name != chain.maskPass || chain.stencilMasks.empty())
    return makeError(pp.loc, "mask pass '" + pp.name + "' draws no mask");
  if (!scene_)
    return makeError(pp.loc,
                     "the masks of this chain need a scene: pass --scene or set "
                     "\"scene\" in the chain");
  for (int r : pp.reads)
    if (plan.resources[size_t(r)].name == graph::kSceneDepth) p.maskDepth = r;
  if (pp.writes.size() != 1 || p.maskDepth < 0)
    return makeError(pp.loc, "mask pass '" + pp.name +
                                 "' must read scene.depth and write one "
                                 "stencil");
  p.stencil = pp.writes[0];
  const graph::PlanResource& st = plan.resources[size_t(p.stencil)];
  p.width = pi.width = st.width;
  p.height = pi.height = st.height;
  pi.bytesWritten = uint64_t(st.width) * uint64_t(st.height) * graph::bytesPerPixel(st.format);
  return masks_.init();
}

// After the textures of a new plan are known: one FBO for the mask pass (its stencil) and per
// composite (output + stencil, if it has one).
void Executor::linkMaskFramebuffers() {
  masks_.beginPlan();
  for (PreparedPass& p : prepared_) {
    if (p.maskKind == 0) continue;
    const uint32_t stencil = p.stencil >= 0 ? resourceTexture(p.stencil, false) : 0;
    if (p.maskKind == 1) {
      p.maskFbo = masks_.framebuffer(0, 0, stencil);
    } else {
      const graph::PlanResource& out = plan_.resources[size_t(p.output)];
      p.maskFbo = masks_.framebuffer(resourceTexture(p.output, false),
                                     glFormat(out.format).attachment, stencil);
    }
  }
}

void Executor::updateRegions(const FrameInputs& in) {
  if (regions_.empty()) return;
  const effect::SceneMaskTriangles scene = [this, &in](const std::string& mask,
                                                       std::vector<float>* xyz) {
    if (scene_) scene_->maskTriangles(mask, in, xyz);
  };
  effect::evaluateRegions(regions_, stencilMasks_, chainMasks_, scene, in.viewProj, plan_.width,
                          plan_.height, &stencilXyz_, &regionRects_, &boxXyz_);
}

PixelRect Executor::passRect(const PreparedPass& p) const {
  if (p.region < 0) return fullRect(p.width, p.height);
  return effect::passRect(regionRects_[size_t(p.region)], regions_[size_t(p.region)].footprint,
                          p.composite, plan_.width, plan_.height, p.width, p.height);
}

PixelRect Executor::passBounds(int k, bool* composite) const {
  const PreparedPass& p = prepared_[size_t(k)];
  if (composite) *composite = p.composite;
  return passRect(p);
}

// The masks' triangles are this frame's, from updateRegions().
void Executor::runMask(const PreparedPass& p, const FrameInputs& in) {
  masks_.clear(p.maskFbo);
  const uint32_t depth = resourceTexture(p.maskDepth, false);
  for (size_t i = 0; i < stencilXyz_.size(); ++i)
    masks_.draw(p.maskFbo, p.width, p.height, stencilXyz_[i], in.viewProj, depth, int(i) + 1);
  glBindVertexArray(vao_);
}

// The composite's program and bindings are set. Its compute twin copies the previous value
// everywhere; then the fragment program draws the effect's result inside the region's bounds
// where the stencil holds the mask's value. A full-screen fragment pass is the slow path on
// GPUs with few raster units (docs/gl-notes.md, "Fragment against compute"): this keeps the
// raster work to the bounds.
void Executor::drawMasked(const PreparedPass& p, const PixelRect& rect) {
  const GLuint prog = p.program->id;
  const GLuint copy = p.copyProgram->id;
  glUseProgram(copy);
  glProgramUniform2f(copy, p.copyLocs[0], float(p.width), float(p.height));
  glProgramUniform2f(copy, p.copyLocs[1], 1.0f / float(p.width), 1.0f / float(p.height));
  glProgramUniform2i(copy, p.copyLocs[2], 0, 0);
  glProgramUniform2i(copy, p.copyLocs[3], p.width, p.height);
  glProgramUniform1i(copy, p.copyLocs[4], 0);
  for (size_t b = 0; b < 2 && b < p.bindings.size(); ++b) {
    if (p.copySizeLocs[b] < 0 || p.bindings[b].resource < 0) continue;
    const graph::PlanResource& r = plan_.resources[size_t(p.bindings[b].resource)];
    glProgramUniform4f(copy, p.copySizeLocs[b], float(r.width), float(r.height),
                       1.0f / float(r.width), 1.0f / float(r.height));
  }
  glBindImageTexture(0, resourceTexture(p.output, false), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     p.imageFormat);
  glDispatchCompute(GLuint((p.width + effect::kGroupX - 1) / effect::kGroupX),
                    GLuint((p.height + effect::kGroupY - 1) / effect::kGroupY), 1);
  glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                  GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  glUseProgram(prog);
  if (rect.empty()) return;
  glBindFramebuffer(GL_FRAMEBUFFER, p.maskFbo);
  glViewport(0, 0, p.width, p.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x0, rect.y0, rect.width(), rect.height());
  if (p.stencilValue > 0) {
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0x00);
    glStencilFunc(GL_EQUAL, p.stencilValue, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  }
  if (p.locInside >= 0) glProgramUniform1i(prog, p.locInside, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  glStencilMask(0xFF);
}

}  // namespace fx::gl
