// The compiler's input: passes and the virtual resources they read and write.
//
// Plain data, no GL. Effects expand into this structure and the raw graph file
// (docs/graph-format.md) loads into it, so scheduling can be tested without a GPU.
//
// Each resource has at most one pass that writes it whole (`writes`); other passes may update it in
// place (`modifies`). Every write makes a new version of the resource, all versions on one
// texture, and a read sees the version made by the last writer declared before the reader
// (docs/compiler.md, "Versions"). A resource marked `history` is read as the previous frame's
// value, so reading it creates no ordering edge and a pass may read and write it (feedback).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/graph/format.h"

namespace fx::graph {

enum class PassKind : uint8_t { scene, mask, fullscreen, masked };

[[nodiscard]] std::string_view passKindName(PassKind k);

// How the executor runs a pass: the one type for an effect's request ("mode" in effect.json),
// the --mode override and the choice made at expansion (engine/effect/glsl_wrap.h). A chosen
// mode is never auto_; raw graphs leave it auto_, and plans then print none.
enum class PassMode : uint8_t { auto_, compute, fragment };

// "auto", "compute" or "fragment".
[[nodiscard]] std::string_view passModeName(PassMode m);

// A resource's position in Graph::resources, which is also its index in Plan::resources
// (compile() keeps declared resources first, in order). Typed so that it cannot be mistaken for
// a pass or program index.
struct ResourceId {
  int32_t index = -1;
  [[nodiscard]] bool valid() const { return index >= 0; }
  bool operator==(ResourceId o) const { return index == o.index; }
  bool operator!=(ResourceId o) const { return index != o.index; }
};

// Size of a resource or of an effect pass's output (size_read.h reads both from JSON). Scales
// resolve as max(1, floor(base * scale)), the rule GL uses for mip levels, so a pyramid of
// 0.5-scaled levels matches a mip chain exactly.
struct SizeSpec {
  enum class Mode : uint8_t { viewport, absolute, relative };
  Mode mode = Mode::viewport;
  double scaleX = 1.0, scaleY = 1.0;  // viewport and relative
  int width = 0, height = 0;          // absolute
  // relative: the name whose size is the base ("of"). In a graph it is a resource. In an effect's
  // pass it is one of the pass's input samplers, and expansion replaces it with the resource that
  // sampler reads, so a compiled graph always names a resource here.
  std::string relativeTo;
  SourceLoc relativeLoc;  // where "of" is written, for errors about it
};

struct ResourceDesc {
  std::string name;
  Format format = Format::rgba16f;
  SizeSpec size;
  bool history = false;   // read in frame N+1 as written in frame N; never aliased
  bool imported = false;  // owned outside the graph (scene buffers, output); never allocated
  bool mips = false;      // read with mipmap filtering: a full mip chain, rebuilt after each write
  // Subresources (engine/graph/subresource.h): above 1, the texture has this many mip levels or
  // array layers, and passes address each as a resource of its own (`name.mip[k]`,
  // `name.layer[j]`) as well as the texture whole (`name`).
  int levels = 1;
  int layers = 1;
  // Levels past the full mip chain of the size this resource resolves to (a texture of levels
  // declared where the size is not known yet: a chain's, engine/effect/chain_levels.h) are
  // textures of their own, 1x1 like the last level, instead of an error. The compiler keeps
  // the texture to the levels its size has; the resources of the levels past it stay where
  // they are, with their names, as ordinary resources. Not part of the graph file format.
  bool levelsPastChain = false;
  SourceLoc loc;
};

struct PassDesc {
  std::string name;
  PassKind kind = PassKind::fullscreen;
  std::string effect;  // the effect instance this pass came from; may be empty
  std::vector<std::string> reads;
  std::vector<std::string> writes;
  // Read the version before this pass and write the next one in place, on the same texture.
  std::vector<std::string> modifies;
  bool sideEffect = false;  // kept even when no output depends on it (readback, screenshot, ...)
  // How the executor will run the pass, and why where it is not the default: chosen once, at
  // chain expansion. The compiler does not interpret them; the plan carries them to the executor.
  PassMode mode = PassMode::auto_;
  std::string modeReason;
  // Pointwise fusion (engine/effect/chain_fuse.h), also carried as is: the passes this one runs
  // as one program, in order, when it runs several; and for a pass that could have been fused
  // into the one before it but was not, why.
  std::vector<std::string> fused;
  std::string fuseNote;
  // Shared-memory tiling (engine/effect/chain_tile.h), carried as is: for a pass that declares a
  // tile, how it runs tiled or why it does not.
  std::string tileNote;
  SourceLoc loc;
};

// Names of the resources a scene provides. Their default descriptors are in importedDefaults().
inline constexpr const char* kSceneColor = "scene.color";
inline constexpr const char* kSceneDepth = "scene.depth";
inline constexpr const char* kSceneVelocity = "scene.velocity";
inline constexpr const char* kSceneNormal = "scene.normal";
inline constexpr const char* kOutput = "output";

// The standard imports with viewport size: scene.color rgba16f, scene.depth depth32f,
// scene.velocity rg16f, scene.normal rgba16f, output rgba8.
[[nodiscard]] const std::vector<ResourceDesc>& importedDefaults();
// The standard descriptor of `name`; null when it is not a standard import.
[[nodiscard]] const ResourceDesc* importedDefault(const std::string& name);

struct Graph {
  std::string file;                     // where it came from, for messages; may be empty
  std::vector<ResourceDesc> resources;  // declared and imported, each name once
  std::vector<PassDesc> passes;         // in declaration order
  std::vector<std::string> outputs;     // the roots culling keeps alive
  int viewportWidth = 1920, viewportHeight = 1080;  // default; the caller may override
};

}  // namespace fx::graph
