// Every problem of a chain in one run, for the commands that report errors (fxgraph validate,
// plan, render and bench). The loaders of chain_load.h stop at the first stage that has errors,
// since the next stage cannot run on a broken input; checkChain() runs each stage on what the
// earlier ones left usable instead, and says which checks could not run, so that one run of a
// command lists every error and warning (docs/errors.md, "Every error in one run").
//
//   effect::ChainReport report = effect::checkChain(source, effect::defaultEffectPath(), {});
//   for (const Error& e : report.errors) ...
#pragma once

#include <functional>
#include <string>
#include <unordered_set>
#include <vector>

#include "engine/core/error.h"
#include "engine/effect/chain.h"
#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"

namespace fx::effect {

struct ChainReport {
  Errors errors;  // in the order of the stages, each text once
  std::vector<Warning> warnings;
  std::vector<std::string> notes;  // "file: note: ..." lines: the checks that did not run, and why

  // Appends the errors whose text is not listed yet.
  void add(const Errors& more);

 private:
  std::unordered_set<std::string> texts_;  // of `errors`: one lookup per add, not a scan
};

// Loads the chain's scene (a resolved path) and gives its mask names, for the mask checks; the
// scene's own errors are the scene stage's. Empty: the scene is not read and the chain's masks
// are checked against none.
using SceneMasksReader = std::function<Result<std::vector<std::string>>(const std::string& path)>;

struct ChainCheckOptions {
  ExpandOptions expand;  // scenePass and masks are set from the scene found here
  // The scene the command would render the chain with (--scene, the chain's "scene", a default
  // scene); unset: the chain's "scene".
  std::function<std::string(const Chain&)> scenePath;
  SceneMasksReader sceneMasks;  // see above
  // What the note names when the graph stage cannot run: validate's shaders are checked after
  // the graph.
  std::string laterChecks = "the graph checks";
};

// The stages, each on what the earlier ones left: the document; the chain's keys and entries
// (an entry that does not parse is left out); the scene; each entry's effect and parameters (an
// entry that does not resolve is left out); the expansion (masks, wiring); the graph, which runs
// only when nothing before it failed, because an expansion without the broken entries is not the
// user's graph.
[[nodiscard]] ChainReport checkChain(const ChainSource& source,
                                     const std::vector<std::string>& searchPath,
                                     const ChainCheckOptions& options);

}  // namespace fx::effect
