// The files `fxgraph plan` and `fxgraph validate` accept, turned into a Graph without GL.
#pragma once

#include <memory>
#include <string>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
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

// A chain expanded as `render` expands it: with its scene's pass and masks when it has a scene
// (`sceneOverride`, else the chain's "scene"), the scene loaded on the CPU only. The chain is
// read once.
struct ChainInput {
  effect::ExpandedChain chain;
  std::unique_ptr<scene::Scene> scene;  // null without one
};
[[nodiscard]] Result<ChainInput> loadChainInput(const effect::ChainSource& source,
                                                const std::string& sceneOverride = "",
                                                bool fuse = true, bool tile = true);

// The default viewport of a chain's plan: render's, 1920 wide at the scene camera's aspect;
// 0x0 (the graph's own) without a scene.
void defaultSceneSize(const ChainInput& input, int camera, int* width, int* height);

// Sets the bounds of the plan's masked and area passes (PlanPass::bounds) for the scene's
// camera `camera` (-1: the default) at animation time `time`.
[[nodiscard]] Status annotateBounds(graph::Plan& plan, const ChainInput& input, int camera,
                                    double time);

}  // namespace fx::cli
