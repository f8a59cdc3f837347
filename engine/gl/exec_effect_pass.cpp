// EffectPass: an effect shader, run as compute (imageStore over the pass's rectangle) or as a
// full-screen fragment triangle (scissored to it).
#include <glad/gl.h>

#include <algorithm>

#include "engine/effect/glsl_source.h"
#include "engine/effect/glsl_wrap.h"
#include "engine/effect/region_bounds.h"
#include "engine/gl/exec_compile.h"
#include "engine/gl/exec_pass.h"
#include "engine/gl/executor.h"
#include "engine/gl/gl_format.h"

namespace fx::gl {
namespace {

void setUniform(const UniformSlot& u, uint32_t program) {
  if (u.location < 0) return;
  const effect::UniformValue& v = u.value;
  if (!v.array.empty()) {
    glProgramUniform1fv(program, u.location, GLsizei(v.array.size()), v.array.data());
    return;
  }
  switch (v.type) {
    case effect::ParamType::int_:
    case effect::ParamType::enum_:
    case effect::ParamType::bool_: glProgramUniform1i(program, u.location, int(v.v[0])); break;
    case effect::ParamType::vec2: glProgramUniform2fv(program, u.location, 1, v.v); break;
    case effect::ParamType::vec3:
    case effect::ParamType::color3: glProgramUniform3fv(program, u.location, 1, v.v); break;
    case effect::ParamType::vec4:
    case effect::ParamType::color4: glProgramUniform4fv(program, u.location, 1, v.v); break;
    default: glProgramUniform1f(program, u.location, v.v[0]); break;
  }
}

void setSize(uint32_t program, int location, int width, int height) {
  if (location >= 0)
    glProgramUniform4f(program, location, float(width), float(height), 1.0f / float(width),
                       1.0f / float(height));
}

// Samplers in PassProgram::samplers order, each on its own texture unit.
Status bindInputs(PrepareContext& c, const effect::PassProgram& prog, EffectPass& p,
                  PassInfo& info) {
  const CachedProgram& cp = *p.program;
  Errors errors;
  int unit = 0;
  for (const effect::SamplerBinding& b : prog.samplers) {
    InputBinding bind;
    bind.unit = unit++;
    bind.history = b.history;
    bind.sampler = c.samplers.get(b.filter, b.wrap);
    bind.sizeLocation = cp.location(b.sampler + "_size");
    if (b.texture >= 0) {
      auto tex = c.assets.get(c.chain.textures[size_t(b.texture)]);
      if (!tex) {
        errors.insert(errors.end(), tex.errors().begin(), tex.errors().end());
        continue;
      }
      bind.texture = tex.value();
      if (const TextureAssets::LutDomain* d = c.assets.lutDomain(bind.texture)) {
        bind.domainMinLocation = cp.location(b.sampler + "_domain_min");
        bind.domainMaxLocation = cp.location(b.sampler + "_domain_max");
        std::copy(d->min, d->min + 3, bind.domainMin);
        std::copy(d->max, d->max + 3, bind.domainMax);
      }
    } else {
      bind.resource = b.id;
      info.bytesRead += texelBytes(c.plan.resources[size_t(b.id.index)]);
    }
    if (int loc = cp.location(b.sampler); loc >= 0) glProgramUniform1i(cp.id, loc, bind.unit);
    p.inputs.push_back(bind);
  }
  if (!errors.empty()) return errors;
  return Ok{};
}

}  // namespace

Result<EffectPass> prepareEffectPass(PrepareContext& c, const graph::PlanPass& pass,
                                     const effect::PassProgram& prog, PassInfo& info) {
  EffectPass p;
  p.mode = pass.mode;
  p.shape = prog.shape;
  auto program = compileProgram(c.programs, prog, p.mode, prog.pass, pass.loc);
  if (!program) return program.errors();
  p.program = program.value();
  p.builtins.lookUp(*p.program);
  p.output = prog.outputId;
  const graph::PlanResource& out = c.plan.resources[size_t(p.output.index)];
  p.width = info.width = out.width;
  p.height = info.height = out.height;
  p.imageFormat = glFormat(out.format).internalFormat;
  p.outputMips = out.mips;
  p.iteration = prog.iteration;
  p.iterations = prog.iterations;
  p.region = prog.region;
  info.bytesWritten = texelBytes(out);
  if (Status st = bindInputs(c, prog, p, info); !st) return st.errors();
  for (const effect::UniformValue& u : prog.uniforms)
    p.uniforms.push_back({p.program->location(u.name), u});
  return p;
}

void EffectPass::bind(const FrameContext& f, const PixelRect& dispatch) const {
  const GLuint prog = program->id;
  glUseProgram(prog);
  builtins.set(prog, f.builtins, {width, height, iteration, iterations, dispatch});
  for (const UniformSlot& u : uniforms) setUniform(u, prog);
  for (const InputBinding& b : inputs) {
    uint32_t tex = b.texture;
    if (b.resource.valid()) {
      tex = f.textures.texture(b.resource, b.history);
      const graph::PlanResource& r = f.plan.resources[size_t(b.resource.index)];
      setSize(prog, b.sizeLocation, r.width, r.height);
    } else if (b.sizeLocation >= 0) {
      GLint w = 1, h = 1;
      glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_WIDTH, &w);
      glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_HEIGHT, &h);
      setSize(prog, b.sizeLocation, w, h);
    }
    // Set every frame: passes with the same source share one program but not one LUT.
    if (b.domainMinLocation >= 0) glProgramUniform3fv(prog, b.domainMinLocation, 1, b.domainMin);
    if (b.domainMaxLocation >= 0) glProgramUniform3fv(prog, b.domainMaxLocation, 1, b.domainMax);
    glBindTextureUnit(GLuint(b.unit), tex);
    glBindSampler(GLuint(b.unit), b.sampler);
  }
}

void EffectPass::run(const FrameContext& f) const {
  const PixelRect rect = f.regions.passRect(region, false, width, height);
  bind(f, rect);
  const uint32_t out = f.textures.texture(output);
  if (rect.empty()) {
    // A region off screen: nothing of this pass can reach the output.
  } else if (mode == effect::PassMode::compute) {
    glBindImageTexture(0, out, 0, GL_FALSE, 0, GL_WRITE_ONLY, imageFormat);
    glDispatchCompute(GLuint(shape.groupsX(rect.width())), GLuint(shape.groupsY(rect.height())), 1);
    // Later passes sample this output (texture fetch), blit or read it back.
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_PIXEL_BUFFER_BARRIER_BIT);
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, f.framebuffers.at(out));
    glViewport(0, 0, width, height);
    const bool scissor = rect != fullRect(width, height);
    if (scissor) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(rect.x0, rect.y0, rect.width(), rect.height());
    }
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (scissor) glDisable(GL_SCISSOR_TEST);
  }
  // Read with mipmap filtering: every level follows level 0 (after the compute barrier).
  if (outputMips) glGenerateTextureMipmap(out);
}

PixelRect RegionState::passRect(effect::RegionId region, bool composite, int width,
                                int height) const {
  if (!region.valid()) return fullRect(width, height);
  const size_t r = size_t(region.index);
  return effect::passRect(rects[r], regions[r].footprint, composite, viewportWidth, viewportHeight,
                          width, height);
}

}  // namespace fx::gl
