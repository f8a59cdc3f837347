// The compiler's output: what to run, in which order, on which physical textures.
//
// A Plan is a value: it compares, serialises (plan_json.h, plan_dot.h) and can be checked against
// a golden file. Indices into `passes` and `resources` are stable for one compile.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <optional>

#include "engine/core/error.h"
#include "engine/core/screen_rect.h"
#include "engine/graph/graph.h"

namespace fx::graph {

struct PlanPass {
  std::string name;
  std::string effect;
  PassKind kind = PassKind::fullscreen;
  std::vector<int> reads;   // indices into Plan::resources
  std::vector<int> writes;  // indices into Plan::resources
  bool culled = false;
  bool sideEffect = false;
  PassMode mode = PassMode::auto_;  // copied from PassDesc; auto_ for raw graphs
  std::string modeReason;
  std::vector<std::string> fused;  // PassDesc::fused, ::fuseNote and ::tileNote, copied
  std::string fuseNote;
  std::string tileNote;
  // Masked and area passes: the pixels of the pass's output it writes, for the camera the plan
  // was made with (engine/effect/region_bounds.h). Unset: the whole output. Not compiled.
  std::optional<PixelRect> bounds;
  int declIndex = 0;  // position in Graph::passes: the key of everything expansion adds to a pass
  SourceLoc loc;
};

struct PlanResource {
  std::string name;
  Format format = Format::rgba16f;
  int width = 0, height = 0;  // resolved against the viewport
  int physical = -1;          // index into Plan::physical; -1 for imported or culled resources
  int first = -1, last = -1;  // lifetime as indices into Plan::passes; -1 when no live pass uses it
  bool history = false;
  bool imported = false;
  bool culled = false;  // no live pass reads or writes it
  bool mips = false;    // a full mip chain (ResourceDesc::mips)
  SourceLoc loc;
};

struct PhysicalTexture {
  int id = 0;
  Format format = Format::rgba16f;
  int width = 0, height = 0;
  uint64_t bytes = 0;  // history textures count twice: they are double-buffered
  bool history = false;
  bool mips = false;           // a full mip chain; its bytes count every level
  std::vector<int> resources;  // the virtual resources placed here, by first use
};

struct Plan {
  int width = 0, height = 0;
  std::vector<PlanPass> passes;         // execution order; culled passes stay in place, flagged
  std::vector<PlanResource> resources;  // Graph::resources first, in order (ResourceId)
  std::vector<PhysicalTexture> physical;
  uint64_t physicalBytes = 0;   // sum over physical
  uint64_t unaliasedBytes = 0;  // what one texture per live non-imported resource would cost
  // Imported scene buffers (scene.color, scene.depth, ...) that live passes read, sorted by name.
  // The scene pass renders exactly these.
  std::vector<std::string> sceneBuffers;

  [[nodiscard]] int findResource(const std::string& name) const;
  [[nodiscard]] int findPass(const std::string& name) const;
};

struct CompileOptions {
  int viewportWidth = 0, viewportHeight = 0;  // 0: use the graph's own viewport
};

// Validate, cull, order, compute lifetimes and allocate physical textures. All problems found by
// validation are reported, each at the location of the pass or resource at fault.
[[nodiscard]] Result<Plan> compile(const Graph& graph, const CompileOptions& options = {});

// Largest side a resource or viewport may have.
inline constexpr int kMaxTextureSide = 16384;

}  // namespace fx::graph
