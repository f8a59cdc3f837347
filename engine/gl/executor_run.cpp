// Executor::runFrame and readback: binds, dispatches and draws; allocates nothing.
#include <glad/gl.h>

#include <chrono>

#include "engine/gl/executor.h"
#include "engine/gl/texture_upload.h"

namespace fx::gl {

uint32_t Executor::resourceTexture(int resource, bool previousFrame) const {
  const ResourceSlot& s = slots_[size_t(resource)];
  if (!s.history) return s.textures[0];
  // Frame N writes textures[N % 2]; the previous frame's value is in the other one.
  const int current = frame_ & 1;
  return s.textures[previousFrame ? 1 - current : current];
}

void Executor::setUniform(const UniformSlot& u, uint32_t program) const {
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

void Executor::runScene(const PreparedPass& p, const FrameInputs& in) {
  auto target = [&](int b) {
    return p.sceneBuffers[b] >= 0 ? resourceTexture(p.sceneBuffers[b], false) : 0u;
  };
  SceneTargets t;
  t.width = p.width;
  t.height = p.height;
  t.color = target(0);
  t.depth = target(1);
  t.velocity = target(2);
  t.normal = target(3);
  scene_->render(in, t);
  // Effect passes assume this state; the scene renderer may have left its own.
  glBindVertexArray(vao_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
}

void Executor::runFrame(const FrameInputs& in) {
  if (timersOn_) timers_.beginFrame();
  glBindVertexArray(vao_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  updateRegions(in);
  for (size_t k = 0; k < prepared_.size(); ++k) {
    const PreparedPass& p = prepared_[k];
    const GLuint prog = p.program ? p.program->id : 0;
    std::chrono::steady_clock::time_point wallStart;
    if (wallTiming_) {
      glFinish();
      wallStart = std::chrono::steady_clock::now();
    }
    if (timersOn_) timers_.begin(int(k));
    auto endPass = [&] {
      if (timersOn_) timers_.end();
      if (wallTiming_) {
        glFinish();
        wallSamples_[k].push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wallStart)
                .count());
      }
    };
    if (p.scene || p.maskKind == 1) {
      if (p.scene)
        runScene(p, in);
      else
        runMask(p, in);
      endPass();
      continue;
    }
    glUseProgram(prog);
    auto set1f = [&](int loc, float v) {
      if (loc >= 0) glProgramUniform1f(prog, loc, v);
    };
    auto set1i = [&](int loc, int v) {
      if (loc >= 0) glProgramUniform1i(prog, loc, v);
    };
    auto setMat = [&](int loc, const float* m) {
      if (loc >= 0) glProgramUniformMatrix4fv(prog, loc, 1, GL_FALSE, m);
    };
    if (p.locResolution >= 0)
      glProgramUniform2f(prog, p.locResolution, float(p.width), float(p.height));
    if (p.locTexel >= 0)
      glProgramUniform2f(prog, p.locTexel, 1.0f / float(p.width), 1.0f / float(p.height));
    set1f(p.locTime, float(in.time));
    set1f(p.locDelta, float(in.deltaTime));
    set1i(p.locFrame, frame_);
    set1i(p.locIteration, p.iteration);
    set1i(p.locIterations, p.iterations);
    set1i(p.locHistoryValid, historyFrames_ > 0 ? 1 : 0);
    set1f(p.locNear, in.nearPlane);
    set1f(p.locFar, in.farPlane);
    setMat(p.locViewProj, in.viewProj);
    setMat(p.locPrevViewProj, in.prevViewProj);
    setMat(p.locInvViewProj, in.invViewProj);
    for (const UniformSlot& u : p.uniforms) setUniform(u, prog);
    for (const Binding& b : p.bindings) {
      uint32_t tex = b.texture;
      if (b.resource >= 0) {
        tex = resourceTexture(b.resource, b.history);
        if (b.sizeLocation >= 0) {
          const graph::PlanResource& r = plan_.resources[size_t(b.resource)];
          glProgramUniform4f(prog, b.sizeLocation, float(r.width), float(r.height),
                             1.0f / float(r.width), 1.0f / float(r.height));
        }
      } else if (b.sizeLocation >= 0) {
        GLint w = 1, h = 1;
        glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_WIDTH, &w);
        glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_HEIGHT, &h);
        glProgramUniform4f(prog, b.sizeLocation, float(w), float(h), 1.0f / float(w),
                           1.0f / float(h));
      }
      // Set every frame: passes with the same source share one program but not one LUT.
      if (b.domainMinLocation >= 0) glProgramUniform3fv(prog, b.domainMinLocation, 1, b.domainMin);
      if (b.domainMaxLocation >= 0) glProgramUniform3fv(prog, b.domainMaxLocation, 1, b.domainMax);
      glBindTextureUnit(GLuint(b.unit), tex);
      glBindSampler(GLuint(b.unit), b.sampler);
    }
    const uint32_t out = resourceTexture(p.output, false);
    const PixelRect rect = passRect(p);
    if (p.maskKind == 2) {
      drawMasked(p, rect);
    } else if (rect.empty()) {
      // A region off screen: nothing of this pass can reach the output.
    } else if (p.mode == effect::ExecMode::compute) {
      if (p.locOrigin >= 0) glProgramUniform2i(prog, p.locOrigin, rect.x0, rect.y0);
      if (p.locExtent >= 0) glProgramUniform2i(prog, p.locExtent, rect.width(), rect.height());
      glBindImageTexture(0, out, 0, GL_FALSE, 0, GL_WRITE_ONLY, p.imageFormat);
      glDispatchCompute(GLuint((rect.width() + effect::kGroupX - 1) / effect::kGroupX),
                        GLuint((rect.height() + effect::kGroupY - 1) / effect::kGroupY), 1);
      // Later passes sample this output (texture fetch), blit or read it back.
      glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                      GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                      GL_PIXEL_BUFFER_BARRIER_BIT);
    } else {
      glBindFramebuffer(GL_FRAMEBUFFER, framebuffers_.at(out));
      glViewport(0, 0, p.width, p.height);
      const bool scissor = rect != fullRect(p.width, p.height);
      if (scissor) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(rect.x0, rect.y0, rect.width(), rect.height());
      }
      glDrawArrays(GL_TRIANGLES, 0, 3);
      if (scissor) glDisable(GL_SCISSOR_TEST);
    }
    // Read with mipmap filtering: every level follows level 0 (after the compute barrier).
    if (p.outputMips) glGenerateTextureMipmap(out);
    endPass();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ++frame_;
  ++historyFrames_;
}

void Executor::setWallTiming(bool on) {
  wallTiming_ = on;
  wallSamples_.assign(prepared_.size(), {});
}

uint32_t Executor::texture(const std::string& resource) const {
  const int r = plan_.findResource(resource);
  if (r < 0 || size_t(r) >= slots_.size()) return 0;
  // After runFrame() the frame counter has advanced: the latest value is the "previous" one.
  return resourceTexture(r, true);
}

Result<Image> Executor::readImage(const std::string& resource) const {
  const int r = plan_.findResource(resource);
  if (r < 0) return makeError({}, "the plan has no resource '" + resource + "'");
  const graph::PlanResource& res = plan_.resources[size_t(r)];
  const uint32_t tex = texture(resource);
  if (!tex) return makeError({}, "resource '" + resource + "' has no texture (culled?)");
  return readTexture(tex, res.format, res.width, res.height);
}

Result<std::vector<uint8_t>> Executor::readRgba8(const std::string& resource) const {
  const int r = plan_.findResource(resource);
  if (r < 0) return makeError({}, "the plan has no resource '" + resource + "'");
  const graph::PlanResource& res = plan_.resources[size_t(r)];
  const uint32_t tex = texture(resource);
  if (!tex) return makeError({}, "resource '" + resource + "' has no texture (culled?)");
  return readTextureRgba8(tex, res.width, res.height);
}

}  // namespace fx::gl
