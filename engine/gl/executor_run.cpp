// Executor::runFrame and readback: binds, dispatches and draws; allocates nothing.
#include <glad/gl.h>

#include <chrono>

#include "engine/core/error_ids.h"
#include "engine/effect/region_bounds.h"
#include "engine/gl/executor.h"
#include "engine/gl/texture_upload.h"

namespace fx::gl {
namespace {

// The state every pass may assume; the scene renderer and the mask pass leave their own.
void resetState(uint32_t vao) {
  glBindVertexArray(vao);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace

void Executor::updateRegions(const FrameInputs& in) {
  if (regions_.regions.empty()) return;
  const effect::SceneMaskTriangles scene = [this, &in](const std::string& mask,
                                                       std::vector<float>* xyz) {
    if (scene_) scene_->maskTriangles(mask, in, xyz);
  };
  effect::evaluateRegions(regions_.regions, regions_.stencilMasks, regions_.chainMasks, scene,
                          in.viewProj, plan_.width, plan_.height, &regions_.stencilXyz,
                          &regions_.rects, &boxXyz_);
}

void Executor::runFrame(const FrameInputs& in) {
  if (timersOn_) timers_.beginFrame();
  resetState(vao_);
  updateRegions(in);
  const FrameContext f{
      in,     textures_, plan_,        regions_, {&in, textures_.frame, historyFrames_ > 0},
      scene_, masks_,    framebuffers_};
  for (size_t k = 0; k < prepared_.size(); ++k) {
    std::chrono::steady_clock::time_point wallStart;
    if (wallTiming_) {
      glFinish();
      wallStart = std::chrono::steady_clock::now();
    }
    if (timersOn_) timers_.begin(int(k));
    const PreparedPass& pass = prepared_[k];
    std::visit([&](const auto& p) { p.run(f); }, pass);
    if (!std::holds_alternative<EffectPass>(pass) && !std::holds_alternative<CompositePass>(pass))
      resetState(vao_);
    if (timersOn_) timers_.end();
    if (wallTiming_) {
      glFinish();
      wallSamples_[k].push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wallStart)
              .count());
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ++textures_.frame;
  ++historyFrames_;
}

PixelRect Executor::passBounds(int k, bool* composite) const {
  const PreparedPass& pass = prepared_[size_t(k)];
  if (composite) *composite = std::holds_alternative<CompositePass>(pass);
  if (const auto* e = std::get_if<EffectPass>(&pass))
    return regions_.passRect(e->region, false, e->width, e->height);
  if (const auto* c = std::get_if<CompositePass>(&pass))
    return regions_.passRect(c->draw.region, true, c->draw.width, c->draw.height);
  return fullRect(passInfo_[size_t(k)].width, passInfo_[size_t(k)].height);
}

void Executor::setWallTiming(bool on) {
  wallTiming_ = on;
  wallSamples_.assign(prepared_.size(), {});
}

uint32_t Executor::texture(const std::string& resource) const {
  const int r = plan_.findResource(resource);
  if (r < 0 || size_t(r) >= textures_.slots.size()) return 0;
  // After runFrame() the frame counter has advanced: the latest value is the "previous" one.
  return textures_.texture(graph::ResourceId{r}, true);
}

namespace {

// A resource's texture and descriptor, or the error both read-backs report.
struct Readable {
  uint32_t texture;
  const graph::PlanResource* resource;
};

Result<Readable> readable(const Executor& ex, const std::string& resource) {
  const int r = ex.plan().findResource(resource);
  if (r < 0)
    return makeError(ErrorId::exec_unknown_resource, {},
                     "the plan has no resource '" + resource + "'");
  const uint32_t tex = ex.texture(resource);
  if (!tex)
    return makeError(ErrorId::exec_unknown_resource, {},
                     "resource '" + resource + "' has no texture (culled?)");
  return Readable{tex, &ex.plan().resources[size_t(r)]};
}

}  // namespace

Result<Image> Executor::readImage(const std::string& resource) const {
  Result<Readable> r = readable(*this, resource);
  if (!r) return r.errors();
  const graph::PlanResource& res = *r->resource;
  return readTexture(r->texture, res.format, res.width, res.height);
}

Result<std::vector<uint8_t>> Executor::readRgba8(const std::string& resource) const {
  Result<Readable> r = readable(*this, resource);
  if (!r) return r.errors();
  return readTextureRgba8(r->texture, r->resource->width, r->resource->height);
}

}  // namespace fx::gl
