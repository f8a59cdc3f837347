// Runs a compiled plan. prepare() turns a Plan plus the expanded chain into GL objects (textures
// from the pool, programs from the cache, uniform locations, FBOs, samplers), one prepared pass
// per live plan pass (exec_pass.h); runFrame() then only binds and dispatches. A frame with
// nothing changed allocates, compiles and looks up nothing.
//
//   Executor ex;
//   ex.setSceneRenderer(&scene);                 // or setImportImage(graph::kSceneColor, ...)
//   if (Status st = ex.prepare(plan, expanded); !st) report(st.errors());
//   ex.runFrame(inputs);                         // every frame
//   Result<Image> out = ex.readImage(graph::kOutput);
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/image.h"
#include "engine/core/screen_rect.h"
#include "engine/effect/glsl_wrap.h"
#include "engine/effect/program.h"
#include "engine/gl/exec_pass.h"
#include "engine/gl/gpu_timers.h"
#include "engine/gl/texture_pool.h"
#include "engine/graph/plan.h"

namespace fx::gl {

struct ExecutorOptions {
  bool timers = true;
  // `fxgraph validate`: compile every program; a mask pass without a scene renderer is skipped
  // instead of being an error.
  bool shadersOnly = false;
};

struct FrameInputs {
  double time = 0.0;
  double deltaTime = 1.0 / 60.0;
  float nearPlane = 0.1f, farPlane = 100.0f;
  float viewProj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float prevViewProj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float invViewProj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  // The factors of viewProj = proj * view and their inverses, for the camera helpers
  // (effects/common/camera.glsl). Column-major, like the matrices above.
  float view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float proj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float invView[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float invProj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

// What ran for one pass, for plans, benchmarks and the viewer.
struct PassInfo {
  std::string name;
  effect::PassMode mode = effect::PassMode::compute;  // the plan's choice
  std::string modeReason;                             // why a pass runs as fragment
  int width = 0, height = 0;
  uint64_t bytesRead = 0, bytesWritten = 0;  // one read of every input texel, one write per output
};

struct ExecutorStats {
  size_t textures = 0, programs = 0, framebuffers = 0, samplers = 0;
  uint64_t textureAllocations = 0, programCompiles = 0;
};

class Executor {
 public:
  Executor();
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // Builds everything the plan needs. On failure (GLSL errors at user locations, unreadable
  // textures) the previous plan stays ready to run.
  [[nodiscard]] Status prepare(const graph::Plan& plan, const effect::ExpandedChain& chain,
                               const ExecutorOptions& options = {});

  // Provides an imported resource (scene.color, ...). Imports not provided are allocated at the
  // plan's size (`output` normally is).
  void setImport(const std::string& name, uint32_t texture);
  // Uploads `image` into a texture of `format` that this executor owns and provides it as the
  // import `name`. The image must have the plan's size (the caller resamples).
  void setImportImage(const std::string& name, const Image& image, graph::Format format);
  // Runs the plan's `scene` pass (not owned; must outlive the executor's use). Without one, a
  // scene pass is skipped and the scene buffers are whatever setImport* provided.
  void setSceneRenderer(ScenePassRenderer* renderer) { scene_ = renderer; }

  // Hot reload: forgets a file's texture so the next prepare() uploads it again. Until then the
  // prepared plan must not run (its bindings name the deleted texture).
  void invalidateTexture(const std::string& path) { assets_.invalidate(path); }

  // Parameter values changed (same structure): refresh uniform values without re-preparing.
  void updateUniforms(const effect::ExpandedChain& chain);

  void runFrame(const FrameInputs& inputs);

  // The texture holding a resource's latest value (for history: this frame's).
  [[nodiscard]] uint32_t texture(const std::string& resource) const;
  [[nodiscard]] Result<Image> readImage(const std::string& resource) const;
  [[nodiscard]] Result<std::vector<uint8_t>> readRgba8(const std::string& resource) const;

  [[nodiscard]] const std::vector<PassInfo>& passes() const { return passInfo_; }
  // The plan pass that passes()[k] runs (its kind, reads and writes).
  [[nodiscard]] const graph::PlanPass& planPass(size_t k) const {
    return plan_.passes[size_t(planPassOf_[k])];
  }
  [[nodiscard]] const graph::Plan& plan() const { return plan_; }
  [[nodiscard]] GpuTimers& timers() { return timers_; }
  // Benchmarks on drivers whose timer queries read 0 (llvmpipe's compute): glFinish around
  // every pass and record CPU wall time. Slow; never on by default.
  void setWallTiming(bool on);
  [[nodiscard]] const std::vector<double>& wallSamplesMs(int pass) const {
    return wallSamples_[size_t(pass)];
  }
  [[nodiscard]] ExecutorStats stats() const;
  // The viewport rectangle of every masked or area entry in the last frame, in
  // ExpandedChain::regions order (engine/effect/region_bounds.h).
  [[nodiscard]] const std::vector<PixelRect>& regionRects() const { return regions_.rects; }
  // Where pass k of passes() wrote in the last frame: its output's pixels, or part of them for
  // the effect passes of a masked or area entry. `composite`: it is that entry's composite.
  [[nodiscard]] PixelRect passBounds(int k, bool* composite = nullptr) const;
  [[nodiscard]] int frame() const { return textures_.frame; }

 private:
  [[nodiscard]] Status preparePasses(const graph::Plan& plan, const effect::ExpandedChain& chain,
                                     const ExecutorOptions& options,
                                     std::vector<PreparedPass>* passes, std::vector<PassInfo>* info,
                                     std::vector<int>* planPasses);
  [[nodiscard]] ResourceTable allocateTextures(const graph::Plan& plan, int* failedResource);
  [[nodiscard]] static Error outOfMemory(const graph::Plan& plan, const TextureKey& key,
                                         int resource);
  void keepFramebuffers();
  void updateRegions(const FrameInputs& inputs);
  [[nodiscard]] uint32_t framebufferFor(uint32_t texture, graph::Format format);

  graph::Plan plan_;
  std::vector<PreparedPass> prepared_;  // in plan order, culled passes left out
  std::vector<PassInfo> passInfo_;      // one per prepared pass
  std::vector<int> planPassOf_;         // the plan pass of each prepared pass
  ResourceTable textures_;              // by plan resource; frame counts frames run
  RegionState regions_;
  std::map<std::string, uint32_t> imports_;  // provided by the caller
  struct OwnedImport {
    uint32_t texture = 0;
    int width = 0, height = 0;
    graph::Format format = graph::Format::rgba16f;
  };
  std::map<std::string, OwnedImport> ownedImports_;  // uploaded by setImportImage
  std::map<uint32_t, uint32_t> framebuffers_;        // texture -> FBO
  SamplerCache samplers_;
  TexturePool pool_;
  ProgramCache programs_;
  TextureAssets assets_;
  GpuTimers timers_;
  ScenePassRenderer* scene_ = nullptr;
  MaskRasterizer masks_;
  std::vector<float> boxXyz_;  // scratch: an area's box
  uint32_t vao_ = 0;
  int historyFrames_ = 0;  // frames since history textures were (re)allocated
  bool timersOn_ = true;
  bool wallTiming_ = false;
  std::vector<std::vector<double>> wallSamples_;  // per prepared pass
};

}  // namespace fx::gl
