// The files `fxgraph plan` and `fxgraph validate` accept, turned into a Graph without GL.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/effect/chain_check.h"
#include "engine/effect/chain_load.h"
#include "engine/effect/program.h"
#include "engine/graph/graph.h"
#include "engine/graph/plan.h"
#include "engine/scene/scene.h"

namespace fx::cli {

enum class InputKind { graph, chain };

// Chain files list "effects" (docs/effect-format.md, "Chains"); anything else is read as a raw
// graph, so a broken graph still gets the graph loader's errors. A `.chain.json` name also means
// a chain.
[[nodiscard]] InputKind detectInputKind(const json::Document& doc);
// A file named *.chain.json is a chain whatever it holds.
[[nodiscard]] bool namedAsChain(const std::string& path);

// A chain expanded as `render` expands it: with its scene's pass and masks when it has a scene
// (`sceneOverride`, else the chain's "scene"), the scene loaded on the CPU only. The chain is
// read once.
struct ChainInput {
  effect::ExpandedChain chain;
  std::unique_ptr<scene::Scene> scene;  // null without one
};
[[nodiscard]] Result<ChainInput> loadChainInput(const effect::ChainSource& source,
                                                const std::string& sceneOverride = "",
                                                bool fuse = true, bool tile = true,
                                                bool levels = true);

// After a failed load of `source` by plan, render or bench: `first`, the load's own errors,
// together with every error of the chain's stages (effect::checkChain, with the scene that
// `scenePath` names read on the CPU), its warnings and notes, then a summary line; returns
// kBadInput.
[[nodiscard]] int reportChainFailure(
    const effect::ChainSource& source,
    const std::function<std::string(const effect::Chain&)>& scenePath, const Errors& first);
// The scene `plan` reads for a chain: --scene (`sceneOverride`), else the chain's "scene".
[[nodiscard]] std::function<std::string(const effect::Chain&)> planScene(std::string sceneOverride);

// The chain checks' scene stage: the masks of a glTF scene read on the CPU only.
[[nodiscard]] Result<std::vector<std::string>> sceneMaskNames(const std::string& path);

// Prints a report: warnings, errors and notes on stderr, then "N errors, W warnings" after
// `what`; returns kBadInput when it has errors, else kOk.
int printReport(const effect::ChainReport& report, const std::string& what);

// The default viewport of a chain's plan: render's, 1920 wide at the scene camera's aspect;
// 0x0 (the graph's own) without a scene.
void defaultSceneSize(const ChainInput& input, int camera, int* width, int* height);

// Sets the bounds of the plan's masked and area passes (PlanPass::bounds) for the scene's
// camera `camera` (-1: the default) at animation time `time`.
[[nodiscard]] Status annotateBounds(graph::Plan& plan, const ChainInput& input, int camera,
                                    double time);

}  // namespace fx::cli
