// Readable differences between two plan JSONs (a golden file and a fresh plan), for
// `fxgraph plan --check` and golden tests:
//   passes[2] "blur/v": culled: expected false, got true
//   resources[4] "bloom/bright": missing key "physical" (expected 2)
//   passes: missing "debug" (expected at [5])
//   memory.physical_bytes: expected 8294400, got 16588800
#pragma once

#include <string>
#include <vector>

#include "engine/core/json_doc.h"

namespace fx::graph {

// One line per difference, in document order; empty when the plans are equal (object key order
// is ignored). Arrays whose elements are all objects with a unique "name" (passes, resources)
// are matched by name, so an inserted pass reads as one difference, not a cascade; their
// elements are labelled `[index in actual] "name"`. Other arrays compare by position; arrays of
// scalars (reads, writes, size) are shown whole.
[[nodiscard]] std::vector<std::string> diffPlanJson(const json::Value& expected,
                                                    const json::Value& actual);

}  // namespace fx::graph
