// Executor::prepare and the object caches it fills. Everything that may allocate, compile or
// look up a uniform happens here, never in runFrame().
#include "engine/gl/executor.h"
#include "engine/core/error_ids.h"

#include <glad/gl.h>

#include <cstdio>

#include "engine/gl/gl_format.h"
#include "engine/gl/texture_upload.h"

namespace fx::gl {

Executor::Executor() { glCreateVertexArrays(1, &vao_); }

Executor::~Executor() {
  for (auto& [tex, fbo] : framebuffers_) glDeleteFramebuffers(1, &fbo);
  for (auto& [name, own] : ownedImports_) glDeleteTextures(1, &own.texture);
  glDeleteVertexArrays(1, &vao_);
}

uint32_t Executor::framebufferFor(uint32_t texture, graph::Format format) {
  if (auto it = framebuffers_.find(texture); it != framebuffers_.end()) return it->second;
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  glNamedFramebufferTexture(fbo, glFormat(format).attachment, texture, 0);
  framebuffers_[texture] = fbo;
  return fbo;
}

void Executor::setImport(const std::string& name, uint32_t texture) { imports_[name] = texture; }

void Executor::setImportImage(const std::string& name, const Image& image, graph::Format format) {
  OwnedImport& own = ownedImports_[name];
  if (!own.texture || own.width != image.width || own.height != image.height ||
      own.format != format) {
    if (own.texture) glDeleteTextures(1, &own.texture);
    own = {createTexture(image, format), image.width, image.height, format};
  } else {
    uploadImage(own.texture, image);
  }
  imports_[name] = own.texture;
  // A running plan picks the new texture up at once.
  const int r = plan_.findResource(name);
  if (r >= 0 && size_t(r) < textures_.slots.size())
    textures_.slots[size_t(r)].textures[0] = own.texture;
}

Status Executor::prepare(const graph::Plan& plan, const effect::ExpandedChain& chain,
                         const ExecutorOptions& options) {
  // Build into locals first so a failure leaves the running plan untouched.
  std::vector<PreparedPass> prepared;
  std::vector<PassInfo> info;
  std::vector<int> planPasses;
  if (Status st = preparePasses(plan, chain, options, &prepared, &info, &planPasses); !st)
    return st;
  // Compiling is all `validate` asks for: the plan's textures are never allocated, so a pass of
  // 16384x16384 costs its compile, not gigabytes and seconds of texture storage, and the running
  // plan (if any) stays as it was.
  if (options.shadersOnly) return Ok{};

  int failedResource = -1;
  ResourceTable textures = allocateTextures(plan, &failedResource);
  if (std::optional<TextureKey> failed = pool_.failure()) {
    pool_.abortPlan();
    return outOfMemory(plan, *failed, failedResource);
  }
  pool_.trim();
  programs_.trimUnused();
  assets_.trimUnused();

  plan_ = plan;
  regions_ = {chain.regions, chain.chainMasks, chain.stencilMasks, {}, {}, plan.width, plan.height};
  regions_.rects.assign(chain.regions.size(), fullRect(plan.width, plan.height));
  prepared_ = std::move(prepared);
  passInfo_ = std::move(info);
  planPassOf_ = std::move(planPasses);
  textures.frame = textures_.frame;  // frames count on across plans (fx_frame)
  textures_ = std::move(textures);
  historyFrames_ = 0;
  keepFramebuffers();
  masks_.beginPlan();
  for (PreparedPass& p : prepared_) linkFramebuffers(p, textures_, plan_, masks_);
  timersOn_ = options.timers;
  if (timersOn_) timers_.reset(int(prepared_.size()));
  return Ok{};
}

// The error for a texture the driver could not create, with its size, format and bytes, and the
// resource it was for: the first resident of the physical texture, or the import, that failed.
Error Executor::outOfMemory(const graph::Plan& plan, const TextureKey& key, int resource) {
  const graph::PlanResource* named = resource >= 0 ? &plan.resources[size_t(resource)] : nullptr;
  const double mib =
      double(uint64_t(key.width) * uint64_t(key.height) * graph::bytesPerPixel(key.format)) /
      double(1 << 20);
  char size[64];
  std::snprintf(size, sizeof size, "%.0f MiB%s", mib, key.mips ? " and its mip levels" : "");
  return makeError(ErrorId::exec_out_of_memory, named ? named->loc : SourceLoc{},
                   "the GL driver cannot allocate a " + std::to_string(key.width) + "x" +
                       std::to_string(key.height) + " " +
                       std::string(graph::formatName(key.format)) + " texture (" + size + ")" +
                       (named ? " for '" + named->name + "'" : "") +
                       "; the previous plan, if any, keeps running");
}

// One prepared pass per live plan pass, of the type its kind runs as (exec_pass.h).
Status Executor::preparePasses(const graph::Plan& plan, const effect::ExpandedChain& chain,
                               const ExecutorOptions& options, std::vector<PreparedPass>* passes,
                               std::vector<PassInfo>* info, std::vector<int>* planPasses) {
  PrepareContext c{plan, chain, programs_, assets_, samplers_, masks_, scene_, options.shadersOnly};
  Errors errors;
  planPasses->clear();
  for (size_t k = 0; k < plan.passes.size(); ++k) {
    const graph::PlanPass& pp = plan.passes[k];
    if (pp.culled) continue;
    // Without a scene renderer the caller provides the scene buffers (an input image).
    if (!scene_ && (pp.kind == graph::PassKind::scene ||
                    (pp.kind == graph::PassKind::mask && options.shadersOnly)))
      continue;
    PassInfo pi;
    pi.name = pp.name;
    pi.mode = pp.mode;
    pi.modeReason = pp.modeReason;
    auto add = [&](auto prepared) {
      if (!prepared) {
        errors.insert(errors.end(), prepared.errors().begin(), prepared.errors().end());
        return;
      }
      passes->push_back(std::move(prepared.value()));
      info->push_back(std::move(pi));
      planPasses->push_back(int(k));
    };
    const effect::PassProgram* prog = chain.programOf(pp.declIndex);
    if (pp.kind == graph::PassKind::scene)
      add(prepareScenePass(c, pp, pi));
    else if (pp.kind == graph::PassKind::mask)
      add(prepareMaskPass(c, pp, pi));
    else if (!prog || pp.mode == effect::PassMode::auto_)
      errors.push_back(makeError(ErrorId::exec_pass_no_program, pp.loc,
                                 "pass '" + pp.name + "' has no program"));
    else if (pp.kind == graph::PassKind::masked)
      add(prepareCompositePass(c, pp, *prog, pi));
    else
      add(prepareEffectPass(c, pp, *prog, pi));
  }
  if (!errors.empty()) return errors;
  return Ok{};
}

// Physical textures: one storage per plan physical texture (two for history), shared by its
// residents, each through a view of its own format where it differs from the storage's.
ResourceTable Executor::allocateTextures(const graph::Plan& plan, int* failedResource) {
  pool_.beginPlan();
  ResourceTable table;
  table.slots.resize(plan.resources.size());
  std::vector<ResourceTable::Slot> physical(plan.physical.size());
  for (size_t k = 0; k < plan.physical.size(); ++k) {
    const graph::PhysicalTexture& ph = plan.physical[k];
    const TextureKey key{ph.format, ph.width, ph.height, ph.mips, ph.levels, ph.layers};
    physical[k].history = ph.history;
    physical[k].textures[0] = pool_.acquire(key);
    if (ph.history) physical[k].textures[1] = pool_.acquire(key);
    if (pool_.failure()) {  // prepare() gives the plan up
      if (!ph.resources.empty()) *failedResource = ph.resources.front();
      return table;
    }
  }
  for (size_t r = 0; r < plan.resources.size(); ++r) {
    const graph::PlanResource& res = plan.resources[r];
    if (res.physical >= 0) {
      table.slots[r] = physical[size_t(res.physical)];
      // View-class aliasing: a resident of another format sees the storage through a view.
      // History textures are never shared, so only textures[0] can need one.
      const graph::PhysicalTexture& ph = plan.physical[size_t(res.physical)];
      const TextureKey key{ph.format, ph.width, ph.height, ph.mips, ph.levels, ph.layers};
      // A mip level or array layer (engine/graph/subresource.h) binds a view of itself alone:
      // a pass samples, renders into or stores to exactly that level.
      if (res.parent >= 0)
        table.slots[r].textures[0] =
            pool_.levelView(key, table.slots[r].textures[0], res.format, res.mip, res.layer);
      else if (res.format != ph.format)
        table.slots[r].textures[0] = pool_.view(key, table.slots[r].textures[0], res.format);
    } else if (res.imported && !res.culled) {
      auto it = imports_.find(res.name);
      table.slots[r].textures[0] = it != imports_.end() && it->second
                                       ? it->second
                                       : pool_.acquire({res.format, res.width, res.height});
      if (pool_.failure()) {
        *failedResource = int(r);
        return table;
      }
    }
  }
  // History starts cleared, so the first frame's reads are defined (and fx_history_valid false).
  for (const ResourceTable::Slot& slot : physical)
    if (slot.history)
      for (uint32_t tex : slot.textures) glClearTexImage(tex, 0, GL_RGBA, GL_FLOAT, nullptr);
  return table;
}

// FBOs are keyed by texture name, and GL reuses the names of deleted textures: keep only the
// FBOs of this plan's fragment outputs.
void Executor::keepFramebuffers() {
  std::map<uint32_t, uint32_t> keep;
  for (const PreparedPass& p : prepared_) {
    const auto* e = std::get_if<EffectPass>(&p);
    if (!e || e->mode != effect::PassMode::fragment) continue;
    const graph::PlanResource& out = plan_.resources[size_t(e->output.index)];
    for (uint32_t tex : textures_.slots[size_t(e->output.index)].textures)
      if (tex) keep[tex] = framebufferFor(tex, out.format);
  }
  for (auto& [tex, fbo] : framebuffers_)
    if (!keep.count(tex)) glDeleteFramebuffers(1, &fbo);
  framebuffers_ = std::move(keep);
}

void Executor::updateUniforms(const effect::ExpandedChain& chain) {
  // Same structure (effect::sameStructure): the regions' footprints and areas and the chain
  // masks' triangles are values too.
  if (chain.regions.size() == regions_.regions.size()) regions_.regions = chain.regions;
  if (chain.chainMasks.size() == regions_.chainMasks.size()) regions_.chainMasks = chain.chainMasks;
  for (size_t k = 0; k < prepared_.size(); ++k) {
    const effect::PassProgram* prog =
        chain.programOf(plan_.passes[size_t(planPassOf_[k])].declIndex);
    EffectPass* e = std::get_if<EffectPass>(&prepared_[k]);
    if (auto* comp = std::get_if<CompositePass>(&prepared_[k])) e = &comp->draw;
    if (!prog || !e || prog->uniforms.size() != e->uniforms.size()) continue;
    for (size_t u = 0; u < e->uniforms.size(); ++u) e->uniforms[u].value = prog->uniforms[u];
  }
}

ExecutorStats Executor::stats() const {
  return {pool_.liveTextures() + assets_.size() + ownedImports_.size(),
          programs_.size(),
          framebuffers_.size(),
          samplers_.size(),
          pool_.allocations(),
          programs_.compiles()};
}

}  // namespace fx::gl
