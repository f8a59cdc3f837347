// Graphviz view of a Plan (`fxgraph plan --dot | dot -Tsvg > plan.svg`).
//
// Passes are boxes labelled with their execution index, resources are ellipses labelled with
// format, size and physical texture (resources sharing a texture share a fill colour). Imported
// resources have a double outline, culled passes and resources are grey and dotted, and reads of
// a history resource (last frame's value) are dashed edges.
#pragma once

#include <string>

#include "engine/graph/plan.h"

namespace fx::graph {

[[nodiscard]] std::string planToDot(const Plan& plan);

}  // namespace fx::graph
