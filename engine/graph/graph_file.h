// Raw graph files: the compiler's input written by hand, for scheduling tests and users' own
// regression tests. The format is documented in docs/graph-format.md (JSON Schema:
// docs/schemas/graph.schema.json).
//
// Errors are reported all at once, each as `file:line:col: error: message` at the offending key
// or value, sorted by position.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/graph/graph.h"
#include "engine/graph/plan.h"

namespace fx::graph {

[[nodiscard]] Result<Graph> loadGraphFile(const std::string& path);
// `file` names the text in locations and becomes Graph::file.
[[nodiscard]] Result<Graph> parseGraph(const std::string& text, const std::string& file);
// The graph of a plainly valid graph file read without a json::Document, which is several times
// faster on large files (engine/graph/graph_file_fast.cpp); nullopt when the text has an error or
// a construct this reader leaves to parseGraph (which reports every error). Where it gives a
// graph, parseGraph gives the same one. parseGraph and loadGraphFile try it first.
[[nodiscard]] std::optional<Graph> readGraphFast(std::string_view text, const std::string& file);
// For callers that have already parsed the file (e.g. to tell a graph from a chain).
[[nodiscard]] Result<Graph> graphFromDocument(const json::Document& doc);

// loadGraphFile + compile: the plan of a graph file, or the errors of either step.
[[nodiscard]] Result<Plan> compileGraphFile(const std::string& path,
                                            const CompileOptions& options = {});

}  // namespace fx::graph
