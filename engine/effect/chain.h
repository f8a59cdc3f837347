// A chain file (docs/effect-format.md, "Chains"): effect instances in order, each with parameter
// overrides. Resolved against the effect library (chain_file.h), then expanded (chain_expand.h)
// into a graph::Graph plus what the executor needs to run every pass.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/effect/effect.h"

namespace fx::effect {

// Area post-processing (docs/masks.md): an entry confined to the screen bounds of a world box.
struct ChainArea {
  std::array<float, 3> center = {0, 0, 0};
  std::array<float, 3> size = {1, 1, 1};  // edge lengths in world units
};

// A mask declared in the chain: world-space planar polygons (the scene's masks come from glTF).
struct ChainMask {
  std::string name;
  std::vector<std::vector<std::array<float, 3>>> polygons;
  std::vector<float> triangles;  // the polygons triangulated: x, y, z a vertex, 3 a triangle
  SourceLoc loc;
};

struct ChainEntry {
  std::string effect;  // effect name, found on the search path
  std::string name;    // instance name; "" means the effect name (then "#2", "#3" for repeats)
  // Overrides by parameter name, clamped into range by resolveChain().
  std::map<std::string, ParamValue> params;
  // Where each override's value is written, for errors about what it names (a LUT file that
  // can't be opened is reported here, not only at the file).
  std::map<std::string, SourceLoc> paramLocs;
  std::vector<json::Node> paramNodes;  // "params" members as written, until resolveChain()
  bool enabled = true;
  std::string mask;               // a mask of the scene or of the chain; "" is full screen
  std::optional<ChainArea> area;  // confine to an area instead (exclusive with `mask`)
  SourceLoc loc, maskLoc;         // maskLoc: the "mask" or "area" value, for errors about it
  SourceLoc effectLoc;            // the "effect" value, for errors about the effect's name
};

struct Chain {
  std::string file;
  std::string dir;
  std::string scene;  // resolved path, "" when none
  std::string input;  // resolved path of the default input image, "" when none
  graph::Format outputFormat = graph::Format::rgba8;
  std::vector<std::string> effectPath;  // extra search folders, resolved, searched first
  std::vector<ChainMask> masks;         // "masks": declared in the chain, by name
  std::vector<ChainEntry> entries;
  bool fuse = true;  // "fuse": false turns pointwise fusion off for this chain
};

// Instance names, as plans, timings and frontier specs show them: an entry's name, else its
// effect, with "#2", "#3", ... on later uses of the same name. Feed it the enabled entries in
// chain order, as the expansion does.
class InstanceNamer {
 public:
  [[nodiscard]] std::string next(const std::string& base) {
    const int n = ++uses_[base];
    return n == 1 ? base : base + "#" + std::to_string(n);
  }

 private:
  std::map<std::string, int> uses_;
};

// A problem that is not an error: a parameter clamped into its range, for example.
struct Warning {
  SourceLoc loc;
  std::string message;
  [[nodiscard]] std::string str() const;  // "file:line:col: warning: message"
};

}  // namespace fx::effect
