// `fxgraph plan --why NAME`: why a pass runs or is culled, and why a resource lives where it does.
//
// The answer is read from the plan alone (docs/graph-format.md, "Explanations"): the chain of
// reasons from a culled pass to the fact that nothing live reads it, from a kept pass to the
// output or side effect it reaches, and for a resource its versions and which resources share
// its texture and why the others of its descriptor do not.
#pragma once

#include <string>

#include "engine/core/error.h"
#include "engine/graph/plan.h"

namespace fx::graph {

// Text lines, each ending in '\n'. A name that is both a pass and a resource explains both.
// An error (graph_why_unknown, with a suggestion) when it is neither.
[[nodiscard]] Result<std::string> explainInPlan(const Plan& plan, const std::string& name);

}  // namespace fx::graph
