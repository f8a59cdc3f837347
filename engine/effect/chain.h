// A chain file (docs/effect-format.md, "Chains"): effect instances in order, each with parameter
// overrides. Expanded (chain_expand.h) into a graph::Graph plus what the executor needs to run
// every pass.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/effect/effect.h"

namespace fx::effect {

struct ChainEntry {
  std::string effect;  // effect name, found on the search path
  std::map<std::string, ParamValue> params;  // overrides, by name
  std::map<std::string, SourceLoc> paramLocs;
  bool enabled = true;
  std::string mask;  // masks arrive with the scene issue; parsed and kept
  SourceLoc loc;
};

struct Chain {
  std::string file;
  std::string dir;
  std::string scene;  // path, relative to the chain file (resolved)
  graph::Format outputFormat = graph::Format::rgba8;
  std::vector<ChainEntry> entries;
};

// A problem that is not an error: a parameter clamped into its range, for example.
struct Warning {
  SourceLoc loc;
  std::string message;
};

}  // namespace fx::effect
