// Runs a compiled plan. prepare() turns a Plan plus the expanded chain into GL objects (textures
// from the pool, programs from the cache, uniform locations, FBOs, samplers); runFrame() then
// only binds and dispatches. A frame with nothing changed allocates, compiles and looks up
// nothing.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/image.h"
#include "engine/core/screen_rect.h"
#include "engine/effect/glsl_wrap.h"
#include "engine/effect/program.h"
#include "engine/gl/gpu_timers.h"
#include "engine/gl/mask_pass.h"
#include "engine/gl/program_cache.h"
#include "engine/gl/scene_pass.h"
#include "engine/gl/texture_assets.h"
#include "engine/gl/texture_pool.h"
#include "engine/graph/plan.h"

namespace fx::gl {

struct ExecutorOptions {
  effect::PassMode force = effect::PassMode::auto_;  // --mode compute|fragment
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
};

// What ran for one pass, for plans, benchmarks and the viewer.
struct PassInfo {
  std::string name;
  effect::ExecMode mode = effect::ExecMode::compute;
  std::string modeReason;  // why a pass runs as fragment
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
  [[nodiscard]] const std::vector<PixelRect>& regionRects() const { return regionRects_; }
  // Where pass k of passes() wrote in the last frame: its output's pixels, or part of them for
  // the effect passes of a masked or area entry. `composite`: it is that entry's composite.
  [[nodiscard]] PixelRect passBounds(int k, bool* composite = nullptr) const;
  [[nodiscard]] int frame() const { return frame_; }

 private:
  struct Binding {
    int unit = 0;
    int resource = -1;     // plan resource index, or -1 for an asset texture
    uint32_t texture = 0;  // asset texture
    bool history = false;
    uint32_t sampler = 0;
    int sizeLocation = -1;
    int domainMinLocation = -1, domainMaxLocation = -1;  // 3D LUTs: NAME_domain_min/max
    float domainMin[3] = {0, 0, 0}, domainMax[3] = {1, 1, 1};
  };
  struct UniformSlot {
    int location = -1;
    effect::UniformValue value;
  };
  struct PreparedPass {
    int planPass = -1;
    bool scene = false;                      // the scene pass: scene_ renders it
    int sceneBuffers[4] = {-1, -1, -1, -1};  // color, depth, velocity, normal resources; -1 none
    // Masks (mask_pass.h): 1 the mask pass, 2 a masked or area composite; 0 neither.
    int maskKind = 0;
    int stencil = -1, maskDepth = -1;  // plan resources: the stencil, scene.depth (mask pass)
    int stencilValue = 0;              // a composite's mask; 0 for an area
    uint32_t maskFbo = 0;
    int locInside = -1;
    int region = -1;  // index into regions_: the pass runs inside that region's bounds
    bool composite = false;
    // A composite's compute twin: copies the previous value over the whole output (fast), so
    // only the stencil-tested draw of the result, inside the bounds, is a fragment pass.
    const CachedProgram* copyProgram = nullptr;
    int copyLocs[6] = {-1, -1, -1, -1, -1, -1};  // resolution, texel, origin, extent, inside, -
    int copySizeLocs[2] = {-1, -1};              // NAME_size of the previous value and result
    const CachedProgram* program = nullptr;
    effect::ExecMode mode = effect::ExecMode::compute;
    std::vector<Binding> bindings;
    std::vector<UniformSlot> uniforms;
    int output = -1;          // plan resource index
    bool outputMips = false;  // rebuild the output's mip chain after the pass
    uint32_t imageFormat = 0;
    int width = 0, height = 0;
    int iteration = 0, iterations = 1;
    // Built-in uniform locations, looked up once.
    int locResolution = -1, locTexel = -1, locTime = -1, locDelta = -1, locFrame = -1;
    int locIteration = -1, locIterations = -1, locHistoryValid = -1, locNear = -1, locFar = -1;
    int locViewProj = -1, locPrevViewProj = -1, locInvViewProj = -1, locOrigin = -1, locExtent = -1;
  };
  struct ResourceSlot {
    uint32_t textures[2] = {0, 0};  // [1] only for history resources
    bool history = false;
  };

  [[nodiscard]] uint32_t resourceTexture(int resource, bool previousFrame) const;
  [[nodiscard]] Status prepareScene(const graph::Plan& plan, int pass, PreparedPass& p,
                                    PassInfo& info);
  void runScene(const PreparedPass& p, const FrameInputs& inputs);
  [[nodiscard]] Status prepareMask(const graph::Plan& plan, const effect::ExpandedChain& chain,
                                   int pass, PreparedPass& p, PassInfo& info);
  void linkMaskFramebuffers();
  void runMask(const PreparedPass& p, const FrameInputs& inputs);
  void updateRegions(const FrameInputs& inputs);
  // Where pass `p` writes this frame: its region's bounds on its output, or all of it.
  [[nodiscard]] PixelRect passRect(const PreparedPass& p) const;
  void drawMasked(const PreparedPass& p, const PixelRect& rect);
  [[nodiscard]] uint32_t framebufferFor(uint32_t texture, graph::Format format);
  [[nodiscard]] uint32_t samplerFor(effect::Filter filter, effect::Wrap wrap);
  void setUniform(const UniformSlot& u, uint32_t program) const;

  graph::Plan plan_;
  std::vector<PreparedPass> prepared_;
  std::vector<PassInfo> passInfo_;
  std::vector<ResourceSlot> slots_;          // by plan resource
  std::map<std::string, uint32_t> imports_;  // provided by the caller
  struct OwnedImport {
    uint32_t texture = 0;
    int width = 0, height = 0;
    graph::Format format = graph::Format::rgba16f;
  };
  std::map<std::string, OwnedImport> ownedImports_;  // uploaded by setImportImage
  std::map<uint32_t, uint32_t> framebuffers_;        // texture -> FBO
  std::map<int, uint32_t> samplers_;                 // filter * 8 + wrap -> sampler object
  TexturePool pool_;
  ProgramCache programs_;
  TextureAssets assets_;
  GpuTimers timers_;
  ScenePassRenderer* scene_ = nullptr;
  MaskRasterizer masks_;
  std::vector<float> boxXyz_;                   // scratch: an area's box
  std::vector<std::vector<float>> stencilXyz_;  // this frame's triangles of each stencil mask
  // From the expanded chain: masked and area entries, the chain's masks, the stencil's masks.
  std::vector<effect::ExpandedChain::Region> regions_;
  std::vector<effect::ChainMask> chainMasks_;
  std::vector<std::string> stencilMasks_;
  std::vector<PixelRect> regionRects_;  // this frame's, by region
  uint32_t vao_ = 0;
  int frame_ = 0;
  int historyFrames_ = 0;  // frames since history textures were (re)allocated
  bool timersOn_ = true;
  bool wallTiming_ = false;
  std::vector<std::vector<double>> wallSamples_;  // per prepared pass
};

}  // namespace fx::gl
