// Plan <-> JSON: the `fxgraph plan --json` output and the golden files tests compare against.
//
// Keys and their order are a contract (docs/architecture.md, "Plan JSON"); see
// docs/graph-format.md for the full list. Output is deterministic: the same plan always gives the
// same bytes.
#pragma once

#include <string>

#include "engine/core/json_doc.h"
#include "engine/graph/plan.h"

namespace fx::graph {

// {"size", "passes", "resources", "physical", "memory", "scene_buffers"} with names, not indices,
// in reads/writes and physical.resources. A resource has a "physical" key only when it is placed
// on one (never for imported or culled resources).
[[nodiscard]] json::Value planToJson(const Plan& plan);

// planToJson as text: two-space indent, short name lists on one line, trailing newline.
[[nodiscard]] std::string planToJsonText(const Plan& plan);

}  // namespace fx::graph
