// The executor's prepared passes: one small type per graph::PassKind, each with its own prepare
// and run. Executor::prepare builds them (all allocation, compilation and uniform look-up
// happens there); Executor::runFrame only runs them, in plan order.
//
//   kind        type            runs
//   scene       ScenePass       the ScenePassRenderer into the scene buffers the plan reads
//   mask        MaskPass        every mask's triangles into the stencil (mask_pass.h)
//   fullscreen  EffectPass      an effect shader, compute or fragment, inside its region's bounds
//   masked      CompositePass   a compute copy of the previous value (none in place: the pass
//                               modifies it), then the effect's result drawn where the stencil
//                               (or an area's scissor) allows
#pragma once

#include <cstdint>
#include <map>
#include <variant>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/screen_rect.h"
#include "engine/effect/program.h"
#include "engine/gl/builtin_uniforms.h"
#include "engine/gl/mask_pass.h"
#include "engine/gl/program_cache.h"
#include "engine/gl/sampler_cache.h"
#include "engine/gl/scene_pass.h"
#include "engine/gl/texture_assets.h"
#include "engine/graph/plan.h"

namespace fx::gl {

struct FrameInputs;
struct PassInfo;

// The textures behind the plan's resources, by graph::ResourceId. A history resource has two:
// frame N writes textures[N % 2] and reads the previous frame's value from the other one.
struct ResourceTable {
  struct Slot {
    uint32_t textures[2] = {0, 0};
    bool history = false;
  };
  std::vector<Slot> slots;
  int frame = 0;

  [[nodiscard]] uint32_t texture(graph::ResourceId r, bool previousFrame = false) const {
    const Slot& s = slots[size_t(r.index)];
    if (!s.history) return s.textures[0];
    const int current = frame & 1;
    return s.textures[previousFrame ? 1 - current : current];
  }
};

// One read (or write) of every texel of a resource: the bytes a pass reports.
[[nodiscard]] inline uint64_t texelBytes(const graph::PlanResource& r) {
  return uint64_t(r.width) * uint64_t(r.height) * graph::bytesPerPixel(r.format);
}

// Masked and area entries in this frame: their rectangles on the viewport (updated every frame
// from the camera) and where each of their passes therefore writes.
struct RegionState {
  std::vector<effect::ExpandedChain::Region> regions;
  std::vector<effect::ChainMask> chainMasks;
  std::vector<std::string> stencilMasks;
  std::vector<PixelRect> rects;                // by region, this frame's
  std::vector<std::vector<float>> stencilXyz;  // this frame's triangles of each stencil mask
  int viewportWidth = 0, viewportHeight = 0;

  // The pixels of a width x height output that a pass of `region` writes (all of them when the
  // pass belongs to no region).
  [[nodiscard]] PixelRect passRect(effect::RegionId region, bool composite, int width,
                                   int height) const;
};

// What prepare reads and fills: the caches live in the executor and outlive one plan.
struct PrepareContext {
  const graph::Plan& plan;
  const effect::ExpandedChain& chain;
  ProgramCache& programs;
  TextureAssets& assets;
  SamplerCache& samplers;
  MaskRasterizer& masks;
  ScenePassRenderer* scene;
  bool shadersOnly;
};

// What a pass reads while the frame runs.
struct FrameContext {
  const FrameInputs& inputs;
  const ResourceTable& textures;
  const graph::Plan& plan;
  const RegionState& regions;
  BuiltinFrame builtins;
  ScenePassRenderer* scene;
  MaskRasterizer& masks;
  const std::map<uint32_t, uint32_t>& framebuffers;  // texture -> FBO, fragment outputs
};

struct ScenePass {
  int width = 0, height = 0;
  graph::ResourceId buffers[4];  // color, depth, velocity, normal; invalid where not rendered
  void run(const FrameContext& f) const;
};

struct MaskPass {
  int width = 0, height = 0;
  graph::ResourceId stencil, sceneDepth;
  uint32_t fbo = 0;  // set once the plan's textures exist
  void run(const FrameContext& f) const;
};

// An input of an effect pass: a plan resource or a texture file.
struct InputBinding {
  int unit = 0;
  graph::ResourceId resource;  // invalid for a texture file
  uint32_t texture = 0;        // the texture file's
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

struct EffectPass {
  const CachedProgram* program = nullptr;
  effect::PassMode mode = effect::PassMode::compute;
  effect::ComputeShape shape;  // the program's, for the dispatch
  BuiltinLocations builtins;
  std::vector<InputBinding> inputs;
  std::vector<UniformSlot> uniforms;  // in PassProgram::uniforms order
  graph::ResourceId output;
  bool outputMips = false;  // rebuild the output's mip chain after the pass
  uint32_t imageFormat = 0;
  int width = 0, height = 0;
  int iteration = 0, iterations = 1;
  effect::RegionId region;

  // Uses the program and binds its uniforms and inputs for this frame.
  void bind(const FrameContext& f, const PixelRect& dispatch) const;
  void run(const FrameContext& f) const;
};

struct CompositePass {
  EffectPass draw;  // the fragment program: the effect's result where the stencil allows
  // Its compute twin copies the previous value over the whole output first (fast), so only the
  // draw inside the bounds is a fragment pass. Null in place: the output holds the previous
  // value already (docs/masks.md, "In place").
  const CachedProgram* copy = nullptr;
  BuiltinLocations copyBuiltins;
  int copySizeLocations[2] = {-1, -1};  // NAME_size of the previous value and the result
  int insideLocation = -1, copyInsideLocation = -1;
  int stencilValue = 0;  // the mask's; 0 for an area (scissor only)
  graph::ResourceId stencil;
  uint32_t fbo = 0;  // output + stencil, set once the plan's textures exist
  void run(const FrameContext& f) const;
  void copyPrevious(const FrameContext& f, uint32_t out) const;
};

using PreparedPass = std::variant<ScenePass, MaskPass, EffectPass, CompositePass>;

// Each fills `info` (size, bytes) and reports errors at the pass's location.
[[nodiscard]] Result<ScenePass> prepareScenePass(PrepareContext& c, const graph::PlanPass& pass,
                                                 PassInfo& info);
[[nodiscard]] Result<MaskPass> prepareMaskPass(PrepareContext& c, const graph::PlanPass& pass,
                                               PassInfo& info);
[[nodiscard]] Result<EffectPass> prepareEffectPass(PrepareContext& c, const graph::PlanPass& pass,
                                                   const effect::PassProgram& program,
                                                   PassInfo& info);
[[nodiscard]] Result<CompositePass> prepareCompositePass(PrepareContext& c,
                                                         const graph::PlanPass& pass,
                                                         const effect::PassProgram& program,
                                                         PassInfo& info);

// Links the mask pass's and composites' framebuffers to this plan's textures.
void linkFramebuffers(PreparedPass& pass, const ResourceTable& textures, const graph::Plan& plan,
                      MaskRasterizer& masks);

}  // namespace fx::gl
