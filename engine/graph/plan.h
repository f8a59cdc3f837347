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
  std::vector<int> reads;     // indices into Plan::resources
  std::vector<int> writes;    // indices into Plan::resources
  std::vector<int> modifies;  // indices into Plan::resources: updated in place (a new version)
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

// One version of a resource (docs/compiler.md, "Versions"): what made it and who reads it.
struct PlanVersion {
  enum class How : uint8_t { incoming, write, modify };
  How how = How::write;      // incoming: an import's contents as the frame starts
  int writer = -1;           // index into Plan::passes; -1 for incoming
  std::vector<int> readers;  // indices into Plan::passes, ascending; culled readers too
};

// "incoming", "write" or "modify".
[[nodiscard]] std::string_view versionHowName(PlanVersion::How how);

// "name@v" for a resource with several versions (the plan's text and DOT), else "name".
[[nodiscard]] std::string versionLabel(const std::string& name, size_t versions, int v);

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
  // Subresources (engine/graph/subresource.h). A texture with levels or layers above 1 is
  // allocated once; its leaves (one per level and layer, layer-major) follow Graph::resources in
  // Plan::resources (before any standard import the compiler adds), from `firstChild`, each
  // with `parent`, `mip` and `layer` set.
  // A leaf shares its texture's physical id; the texture's lifetime spans all its leaves.
  int levels = 1, layers = 1;
  int firstChild = -1;  // the texture's first leaf; -1 for a resource without subresources
  int parent = -1;      // a leaf's texture; -1 otherwise
  int mip = 0, layer = 0;
  [[nodiscard]] int childCount() const { return firstChild < 0 ? 0 : levels * layers; }
  // Filled only where versions matter: a resource some pass modifies, or an import written this
  // frame whose incoming contents a pass reads. Empty otherwise (one version, nothing to show).
  std::vector<PlanVersion> versions;
  SourceLoc loc;
};

// Something the plan's reader should know that is not an error (docs/compiler.md, "Notes").
struct PlanNote {
  enum class Kind : uint8_t { warning, note };
  Kind kind = Kind::note;
  std::string text;
  SourceLoc loc;
};

// How live resources share memory (docs/compiler.md, "Physical allocation").
enum class AliasStrategy : uint8_t {
  descriptor,  // equal format and size share one texture
  viewClass,   // equal view class (format.h) and size share one storage, seen through a view per
               // format
};

// "descriptor" or "view-class"; parseAliasStrategy is its inverse.
[[nodiscard]] std::string_view aliasStrategyName(AliasStrategy s);
[[nodiscard]] std::optional<AliasStrategy> parseAliasStrategy(std::string_view name);

// One allocation: a texture's immutable storage, and the formats its residents view it in.
struct PhysicalTexture {
  int id = 0;
  Format format = Format::rgba16f;  // the storage's format: its first resident's
  int width = 0, height = 0;
  uint64_t bytes = 0;  // history textures count twice: they are double-buffered
  bool history = false;
  bool mips = false;           // a full mip chain; its bytes count every level
  int levels = 1, layers = 1;  // declared subresources; bytes count each level of each layer
  std::vector<int> resources;  // the virtual resources placed here, by first use
  // The other formats its residents see it in, by first use: empty unless view-class aliasing
  // placed several formats of one class here. The executor makes a texture view of the storage
  // for each.
  std::vector<Format> views;
};

struct Plan {
  int width = 0, height = 0;
  AliasStrategy alias = AliasStrategy::viewClass;  // CompileOptions::alias
  std::vector<PlanPass> passes;         // execution order; culled passes stay in place, flagged
  std::vector<PlanResource> resources;  // Graph::resources first, in order (ResourceId)
  std::vector<PhysicalTexture> physical;
  uint64_t physicalBytes = 0;   // sum over physical
  uint64_t unaliasedBytes = 0;  // what one texture per live non-imported resource would cost
  // The most bytes of live non-imported resources alive at one pass: the floor that aliasing
  // memory of any size and format could reach (docs/compiler.md, "Aliasing memory of any size").
  uint64_t peakLiveBytes = 0;
  // Imported scene buffers (scene.color, scene.depth, ...) that live passes read, sorted by name.
  // The scene pass renders exactly these.
  std::vector<std::string> sceneBuffers;
  std::vector<PlanNote> notes;  // warnings and notes, in pass then resource order
  std::vector<int> outputs;     // Graph::outputs as indices into resources, for explanations

  [[nodiscard]] int findResource(const std::string& name) const;
  [[nodiscard]] int findPass(const std::string& name) const;
  // The version of resource r that pass `pass` (an index into passes) reads or modifies, -1 when
  // it does neither or r has no versions.
  [[nodiscard]] int versionReadBy(int r, int pass) const;
};

// The version of resource r (an index into Plan::resources) that pass i (into Plan::passes) made
// by writing or modifying it; 0 where r has one version or i made none.
[[nodiscard]] int versionMadeBy(const Plan& plan, int r, int i);

struct CompileOptions {
  int viewportWidth = 0, viewportHeight = 0;  // 0: use the graph's own viewport
  // View classes never need more memory than descriptors (docs/compiler.md, "View classes"), so
  // they are the default; `--alias descriptor` compares.
  AliasStrategy alias = AliasStrategy::viewClass;
};

// Validate, cull, order, compute lifetimes and allocate physical textures. All problems found by
// validation are reported, each at the location of the pass or resource at fault.
[[nodiscard]] Result<Plan> compile(const Graph& graph, const CompileOptions& options = {});

// Largest side a resource or viewport may have.
inline constexpr int kMaxTextureSide = 16384;

}  // namespace fx::graph
