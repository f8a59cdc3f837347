// CompositePass: a masked or area entry's result put back into the chain (chain_mask.h).
#include <glad/gl.h>

#include "engine/core/error_ids.h"
#include "engine/effect/chain_mask.h"
#include "engine/gl/exec_compile.h"
#include "engine/gl/exec_pass.h"
#include "engine/gl/executor.h"
#include "engine/gl/gl_format.h"

namespace fx::gl {

Result<CompositePass> prepareCompositePass(PrepareContext& c, const graph::PlanPass& pass,
                                           const effect::PassProgram& prog, PassInfo& info) {
  CompositePass p;
  auto draw = prepareEffectPass(c, pass, prog, info);
  if (!draw) return draw.errors();
  p.draw = std::move(draw.value());
  const effect::ExpandedChain::Region& region = c.chain.regions[size_t(prog.region.index)];
  // Without a scene there is no camera to project the area's box with.
  if (region.area && !c.scene && !c.shadersOnly)
    return makeError(ErrorId::exec_area_needs_scene, pass.loc,
                     "the area of '" + region.instance +
                         "' needs a scene: pass --scene or set \"scene\" in the chain");
  p.stencilValue = region.stencil;
  p.insideLocation = p.draw.program->location(effect::kMaskedInside);
  for (int r : pass.reads)
    if (c.plan.resources[size_t(r)].format == graph::Format::depth24_stencil8)
      p.stencil = graph::ResourceId{r};
  // In place (the pass modifies the previous value, docs/masks.md "In place"): the output holds
  // the previous value already, so there is nothing to copy.
  if (!pass.modifies.empty()) return p;

  auto copy =
      compileProgram(c.programs, prog, effect::PassMode::compute, prog.pass + " (copy)", pass.loc);
  if (!copy) return copy.errors();
  p.copy = copy.value();
  p.copyBuiltins.lookUp(*p.copy);
  p.copyInsideLocation = p.copy->location(effect::kMaskedInside);
  // The copy reads the same inputs as the draw, on the same texture units.
  for (size_t b = 0; b < prog.samplers.size() && b < 2; ++b) {
    p.copySizeLocations[b] = p.copy->location(prog.samplers[b].sampler + "_size");
    if (int loc = p.copy->location(prog.samplers[b].sampler); loc >= 0)
      glProgramUniform1i(p.copy->id, loc, p.draw.inputs[b].unit);
  }
  return p;
}

// The draw's program and inputs are bound first. Unless the composite works in place, its
// compute twin copies the previous value everywhere; then the fragment program draws the effect's
// result inside the region's bounds where the stencil holds the mask's value. A full-screen
// fragment pass is the slow path on GPUs with few raster units (docs/gl-notes.md): this keeps the
// raster work to the bounds.
void CompositePass::run(const FrameContext& f) const {
  const EffectPass& d = draw;
  const PixelRect rect = f.regions.passRect(d.region, true, d.width, d.height);
  d.bind(f, rect);
  const GLuint prog = d.program->id;
  const uint32_t out = f.textures.texture(d.output);
  if (copy) copyPrevious(f, out);
  glUseProgram(prog);
  if (!rect.empty()) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, d.width, d.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x0, rect.y0, rect.width(), rect.height());
    if (stencilValue > 0) {
      glEnable(GL_STENCIL_TEST);
      glStencilMask(0x00);
      glStencilFunc(GL_EQUAL, stencilValue, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    if (insideLocation >= 0) glProgramUniform1i(prog, insideLocation, 1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
  }
  if (d.outputMips) glGenerateTextureMipmap(out);
}

// The compute twin: the previous value over the whole output, on the draw's texture units.
void CompositePass::copyPrevious(const FrameContext& f, uint32_t out) const {
  const EffectPass& d = draw;
  const GLuint twin = copy->id;
  glUseProgram(twin);
  copyBuiltins.set(twin, f.builtins,
                   {d.width, d.height, d.iteration, d.iterations, fullRect(d.width, d.height)});
  glProgramUniform1i(twin, copyInsideLocation, 0);
  for (size_t b = 0; b < 2 && b < d.inputs.size(); ++b) {
    if (copySizeLocations[b] < 0 || !d.inputs[b].resource.valid()) continue;
    const graph::PlanResource& r = f.plan.resources[size_t(d.inputs[b].resource.index)];
    glProgramUniform4f(twin, copySizeLocations[b], float(r.width), float(r.height),
                       1.0f / float(r.width), 1.0f / float(r.height));
  }
  glBindImageTexture(0, out, 0, GL_FALSE, 0, GL_WRITE_ONLY, d.imageFormat);
  glDispatchCompute(GLuint(d.shape.groupsX(d.width)), GLuint(d.shape.groupsY(d.height)), 1);
  glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                  GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

void linkFramebuffers(PreparedPass& pass, const ResourceTable& textures, const graph::Plan& plan,
                      MaskRasterizer& masks) {
  if (auto* mask = std::get_if<MaskPass>(&pass)) {
    mask->fbo = masks.framebuffer(0, 0, textures.texture(mask->stencil));
  } else if (auto* comp = std::get_if<CompositePass>(&pass)) {
    const graph::PlanResource& out = plan.resources[size_t(comp->draw.output.index)];
    const uint32_t stencil = comp->stencil.valid() ? textures.texture(comp->stencil) : 0;
    comp->fbo = masks.framebuffer(textures.texture(comp->draw.output),
                                  glFormat(out.format).attachment, stencil);
  }
}

}  // namespace fx::gl
