// Executor::prepare and the object caches it fills. Everything that may allocate, compile or
// look up a uniform happens here, never in runFrame().
#include "engine/gl/executor.h"

#include <glad/gl.h>

#include <algorithm>

#include "engine/effect/chain_mask.h"
#include "engine/effect/glsl_source.h"
#include "engine/gl/gl_format.h"
#include "engine/gl/texture_upload.h"

namespace fx::gl {
namespace {

GLint glFilter(effect::Filter f, bool min) {
  switch (f) {
    case effect::Filter::nearest: return GL_NEAREST;
    case effect::Filter::linear: return GL_LINEAR;
    case effect::Filter::mipmap: return min ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR;
  }
  return GL_LINEAR;
}

GLint glWrap(effect::Wrap w) {
  switch (w) {
    case effect::Wrap::clamp: return GL_CLAMP_TO_EDGE;
    case effect::Wrap::repeat: return GL_REPEAT;
    case effect::Wrap::mirror: return GL_MIRRORED_REPEAT;
  }
  return GL_CLAMP_TO_EDGE;
}

}  // namespace

Executor::Executor() { glCreateVertexArrays(1, &vao_); }

Executor::~Executor() {
  for (auto& [tex, fbo] : framebuffers_) glDeleteFramebuffers(1, &fbo);
  for (auto& [key, s] : samplers_) glDeleteSamplers(1, &s);
  for (auto& [name, own] : ownedImports_) glDeleteTextures(1, &own.texture);
  glDeleteVertexArrays(1, &vao_);
}

uint32_t Executor::samplerFor(effect::Filter filter, effect::Wrap wrap) {
  const int key = int(filter) * 8 + int(wrap);
  if (auto it = samplers_.find(key); it != samplers_.end()) return it->second;
  GLuint s = 0;
  glCreateSamplers(1, &s);
  glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, glFilter(filter, true));
  glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, glFilter(filter, false));
  for (GLenum axis : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glSamplerParameteri(s, axis, glWrap(wrap));
  samplers_[key] = s;
  return s;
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
  if (r >= 0 && size_t(r) < slots_.size()) slots_[size_t(r)].textures[0] = own.texture;
}

Status Executor::prepare(const graph::Plan& plan, const effect::ExpandedChain& chain,
                         const ExecutorOptions& options) {
  // Build into locals first so a failure leaves the running plan untouched.
  std::vector<PreparedPass> prepared;
  std::vector<PassInfo> info;
  Errors errors;
  for (size_t k = 0; k < plan.passes.size(); ++k) {
    const graph::PlanPass& pp = plan.passes[k];
    if (pp.culled) continue;
    if (pp.kind == graph::PassKind::scene || pp.kind == graph::PassKind::mask) {
      // Without a scene renderer the caller provides the scene buffers (an input image).
      if (!scene_ && (pp.kind == graph::PassKind::scene || options.shadersOnly)) continue;
      PreparedPass p;
      PassInfo pi;
      if (Status st = pp.kind == graph::PassKind::scene ? prepareScene(plan, int(k), p, pi)
                                                        : prepareMask(plan, chain, int(k), p, pi);
          !st) {
        errors.insert(errors.end(), st.errors().begin(), st.errors().end());
        continue;
      }
      prepared.push_back(std::move(p));
      info.push_back(std::move(pi));
      continue;
    }
    const effect::PassProgram* prog = chain.findProgram(pp.name);
    if (!prog) {
      errors.push_back(makeError(pp.loc, "pass '" + pp.name + "' has no program"));
      continue;
    }
    PreparedPass p;
    p.planPass = int(k);
    PassInfo pi;
    pi.name = pp.name;
    // A masked composite draws with the stencil test: fragment only.
    const bool masked = pp.kind == graph::PassKind::masked;
    p.mode = pi.mode = masked ? effect::ExecMode::fragment
                              : effect::chooseMode(*prog, options.force, &pi.modeReason);
    if (masked) pi.modeReason = "stencil-tested composite";
    const std::string source = effect::wrapShader(*prog, p.mode);
    std::string rawLog;
    auto program = programs_.get(source, p.mode == effect::ExecMode::compute, prog->pass, &rawLog);
    if (!program) {
      const SourceLoc at = pp.loc;
      if (rawLog.empty())
        errors.insert(errors.end(), program.errors().begin(), program.errors().end());
      for (const Error& e : effect::mapCompileLog(rawLog, prog->source, at)) errors.push_back(e);
      continue;
    }
    p.program = program.value();
    const CachedProgram& cp = *p.program;
    p.output = plan.findResource(prog->output);
    const graph::PlanResource& out = plan.resources[size_t(p.output)];
    p.width = pi.width = out.width;
    p.height = pi.height = out.height;
    p.imageFormat = glFormat(out.format).internalFormat;
    p.outputMips = out.mips;
    p.iteration = prog->iteration;
    p.iterations = prog->iterations;
    pi.bytesWritten = uint64_t(out.width) * uint64_t(out.height) * graph::bytesPerPixel(out.format);
    int unit = 0;
    for (const effect::SamplerBinding& b : prog->samplers) {
      Binding bind;
      bind.unit = unit++;
      bind.history = b.history;
      bind.sampler = samplerFor(b.filter, b.wrap);
      bind.sizeLocation = cp.location(b.sampler + "_size");
      if (b.texture >= 0) {
        auto tex = assets_.get(chain.textures[size_t(b.texture)]);
        if (!tex) {
          errors.insert(errors.end(), tex.errors().begin(), tex.errors().end());
          continue;
        }
        bind.texture = tex.value();
        if (const TextureAssets::LutDomain* d = assets_.lutDomain(bind.texture)) {
          bind.domainMinLocation = cp.location(b.sampler + "_domain_min");
          bind.domainMaxLocation = cp.location(b.sampler + "_domain_max");
          std::copy(d->min, d->min + 3, bind.domainMin);
          std::copy(d->max, d->max + 3, bind.domainMax);
        }
      } else {
        bind.resource = plan.findResource(b.resource);
        const graph::PlanResource& in = plan.resources[size_t(bind.resource)];
        pi.bytesRead += uint64_t(in.width) * uint64_t(in.height) * graph::bytesPerPixel(in.format);
      }
      if (int loc = cp.location(b.sampler); loc >= 0) glProgramUniform1i(cp.id, loc, bind.unit);
      p.bindings.push_back(bind);
    }
    for (const effect::UniformValue& u : prog->uniforms)
      p.uniforms.push_back({cp.location(u.name), u});
    p.locResolution = cp.location("fx_resolution");
    p.locTexel = cp.location("fx_texel");
    p.locTime = cp.location("fx_time");
    p.locDelta = cp.location("fx_delta_time");
    p.locFrame = cp.location("fx_frame");
    p.locIteration = cp.location("fx_iteration");
    p.locIterations = cp.location("fx_iterations");
    p.locHistoryValid = cp.location("fx_history_valid");
    p.locNear = cp.location("fx_near");
    p.locFar = cp.location("fx_far");
    p.locViewProj = cp.location("fx_view_proj");
    p.locPrevViewProj = cp.location("fx_prev_view_proj");
    p.locInvViewProj = cp.location("fx_inv_view_proj");
    p.locOrigin = cp.location("fx_origin");
    p.locExtent = cp.location("fx_extent");
    if (masked) {
      p.maskKind = 2;
      p.locInside = cp.location(effect::kMaskedInside);
      for (int r : pp.reads)
        if (plan.resources[size_t(r)].format == graph::Format::depth24_stencil8) p.stencil = r;
    }
    if (masked) {
      auto copy = programs_.get(effect::wrapShader(*prog, effect::ExecMode::compute), true,
                                prog->pass + " (copy)", &rawLog);
      if (!copy) {
        errors.insert(errors.end(), copy.errors().begin(), copy.errors().end());
        continue;
      }
      p.copyProgram = copy.value();
      const CachedProgram& cc = *p.copyProgram;
      const char* names[5] = {"fx_resolution", "fx_texel", "fx_origin", "fx_extent",
                              effect::kMaskedInside};
      for (int i = 0; i < 5; ++i) p.copyLocs[i] = cc.location(names[i]);
      for (size_t b = 0; b < prog->samplers.size() && b < 2; ++b) {
        p.copySizeLocs[b] = cc.location(prog->samplers[b].sampler + "_size");
        if (int loc = cc.location(prog->samplers[b].sampler); loc >= 0)
          glProgramUniform1i(cc.id, loc, p.bindings[b].unit);
      }
    }
    for (size_t r = 0; r < chain.regions.size(); ++r) {
      const effect::ExpandedChain::Region& region = chain.regions[r];
      if (region.composite == pp.name) {
        p.region = int(r);
        p.composite = true;
        p.stencilValue = region.stencil;
        // Without a scene there is no camera to project the area's box with.
        if (region.area && !scene_ && !options.shadersOnly)
          errors.push_back(makeError(pp.loc, "the area of '" + region.instance +
                                                 "' needs a scene: pass --scene or set \"scene\" "
                                                 "in the chain"));
      }
      if (std::find(region.passes.begin(), region.passes.end(), pp.name) != region.passes.end())
        p.region = int(r);
    }
    prepared.push_back(std::move(p));
    info.push_back(std::move(pi));
  }
  if (!errors.empty()) return errors;

  // Physical textures: one per plan physical texture (two for history), shared by residents.
  pool_.beginPlan();
  std::vector<ResourceSlot> slots(plan.resources.size());
  std::vector<ResourceSlot> physical(plan.physical.size());
  for (size_t k = 0; k < plan.physical.size(); ++k) {
    const graph::PhysicalTexture& ph = plan.physical[k];
    const TextureKey key{ph.format, ph.width, ph.height, ph.mips};
    physical[k].history = ph.history;
    physical[k].textures[0] = pool_.acquire(key);
    if (ph.history) physical[k].textures[1] = pool_.acquire(key);
  }
  for (size_t r = 0; r < plan.resources.size(); ++r) {
    const graph::PlanResource& res = plan.resources[r];
    if (res.physical >= 0) {
      slots[r] = physical[size_t(res.physical)];
    } else if (res.imported && !res.culled) {
      auto it = imports_.find(res.name);
      slots[r].textures[0] = it != imports_.end() && it->second
                                 ? it->second
                                 : pool_.acquire({res.format, res.width, res.height});
    }
  }
  pool_.trim();
  programs_.trimUnused();
  assets_.trimUnused();

  // History starts cleared, so the first frame's reads are defined (and fx_history_valid false).
  for (size_t k = 0; k < physical.size(); ++k)
    if (physical[k].history)
      for (uint32_t tex : physical[k].textures) glClearTexImage(tex, 0, GL_RGBA, GL_FLOAT, nullptr);

  plan_ = plan;
  regions_ = chain.regions;
  chainMasks_ = chain.chainMasks;
  stencilMasks_ = chain.stencilMasks;
  regionRects_.assign(regions_.size(), fullRect(plan.width, plan.height));
  prepared_ = std::move(prepared);
  passInfo_ = std::move(info);
  slots_ = std::move(slots);
  historyFrames_ = 0;
  // FBOs are keyed by texture name, and GL reuses the names of deleted textures: keep only the
  // FBOs of this plan's fragment outputs.
  std::map<uint32_t, uint32_t> keep;
  for (const PreparedPass& p : prepared_) {
    if (p.scene || p.maskKind == 1 || p.mode != effect::ExecMode::fragment) continue;
    const graph::PlanResource& out = plan_.resources[size_t(p.output)];
    for (uint32_t tex : slots_[size_t(p.output)].textures)
      if (tex) keep[tex] = framebufferFor(tex, out.format);
  }
  for (auto& [tex, fbo] : framebuffers_)
    if (!keep.count(tex)) glDeleteFramebuffers(1, &fbo);
  framebuffers_ = std::move(keep);
  linkMaskFramebuffers();
  timersOn_ = options.timers;
  if (timersOn_) timers_.reset(int(prepared_.size()));
  return Ok{};
}

void Executor::updateUniforms(const effect::ExpandedChain& chain) {
  // Same structure (effect::sameStructure): the regions' footprints and areas and the chain
  // masks' triangles are values too.
  if (chain.regions.size() == regions_.size()) regions_ = chain.regions;
  if (chain.chainMasks.size() == chainMasks_.size()) chainMasks_ = chain.chainMasks;
  for (PreparedPass& p : prepared_) {
    const effect::PassProgram* prog = chain.findProgram(plan_.passes[size_t(p.planPass)].name);
    if (!prog || prog->uniforms.size() != p.uniforms.size()) continue;
    for (size_t k = 0; k < p.uniforms.size(); ++k) p.uniforms[k].value = prog->uniforms[k];
  }
}

ExecutorStats Executor::stats() const {
  ExecutorStats s;
  s.textures = pool_.liveTextures() + assets_.size() + ownedImports_.size();
  s.programs = programs_.size();
  s.framebuffers = framebuffers_.size();
  s.samplers = samplers_.size();
  s.textureAllocations = pool_.allocations();
  s.programCompiles = programs_.compiles();
  return s;
}

}  // namespace fx::gl
