// The files `fxgraph plan` (and later `render` and `bench`) accept, turned into a Graph.
#pragma once

#include <string>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/graph/graph.h"

namespace fx::cli {

enum class InputKind { graph, chain };

// Chain files list "effects" (DESIGN.md "Chain file"); anything else is read as a raw graph, so
// a broken graph still gets the graph loader's errors. A `.chain.json` name also means a chain.
[[nodiscard]] InputKind detectInputKind(const json::Document& doc);

// Loads a raw graph file, or expands a chain file into its graph.
[[nodiscard]] Result<graph::Graph> loadGraphInput(const std::string& path);

}  // namespace fx::cli
