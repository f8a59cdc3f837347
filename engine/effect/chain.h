// A chain file (docs/effect-format.md, "Chains"): effect instances in order, each with parameter
// overrides. Resolved against the effect library (chain_file.h), then expanded (chain_expand.h)
// into a graph::Graph plus what the executor needs to run every pass.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/effect/effect.h"

namespace fx::effect {

struct ChainEntry {
  std::string effect;  // effect name, found on the search path
  std::string name;    // instance name; "" means the effect name (then "#2", "#3" for repeats)
  // Overrides by parameter name, clamped into range by resolveChain().
  std::map<std::string, ParamValue> params;
  std::vector<json::Node> paramNodes;  // "params" members as written, until resolveChain()
  bool enabled = true;
  std::string mask;  // a mask of the scene (the scene issue); "" is full screen
  SourceLoc loc;
};

struct Chain {
  std::string file;
  std::string dir;
  std::string scene;  // resolved path, "" when none
  std::string input;  // resolved path of the default input image, "" when none
  graph::Format outputFormat = graph::Format::rgba8;
  std::vector<std::string> effectPath;  // extra search folders, resolved, searched first
  std::vector<ChainEntry> entries;
};

// A problem that is not an error: a parameter clamped into its range, for example.
struct Warning {
  SourceLoc loc;
  std::string message;
  [[nodiscard]] std::string str() const;  // "file:line:col: warning: message"
};

}  // namespace fx::effect
