// The default `fxgraph plan` output: a readable summary of a Plan as aligned tables.
#pragma once

#include <cstdint>
#include <string>

#include "engine/graph/plan.h"

namespace fx::graph {

// Passes in execution order (kind, effect, reads, writes, culled / side effect), resources
// (format, size, physical texture, lifetime), physical textures, memory with the aliasing
// ratio, and the scene buffers the scene pass renders. Ends with a newline.
[[nodiscard]] std::string planToText(const Plan& plan);

// "512 B", "4.0 KiB", "7.9 MiB", "1.2 GiB".
[[nodiscard]] std::string humanBytes(uint64_t bytes);

}  // namespace fx::graph
