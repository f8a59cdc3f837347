// Reading a size from JSON: the one reader, with one set of rules and messages, for the resources
// of a graph file (docs/graph-format.md) and the passes of an effect (docs/effect-format.md):
//   {"scale": s} or {"scale": [sx, sy]}, either with an optional "of": NAME, or {"of": NAME}
//   {"width": w, "height": h}
#pragma once

#include <string>

#include "engine/core/json_read.h"
#include "engine/graph/graph.h"

namespace fx::graph {

// `what` names the size in messages: "size of resource 'bright'", "size of pass 'down'". The name
// in "of" is kept as written, in relativeTo at relativeLoc: what it may name (a resource of the
// graph, an input sampler of the pass) is the caller's check.
[[nodiscard]] Result<SizeSpec> readSize(const json::Node& node, const std::string& what);

}  // namespace fx::graph
