// Pieces of the graph file loader shared by graph_file.cpp and graph_file_resource.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/json_read.h"
#include "engine/graph/graph.h"

namespace fx::graph::detail {

// A resource name used somewhere in the file, checked once every name is known.
struct NameRef {
  std::string name;
  json::Node node;   // the string value, for the error location
  std::string role;  // "pass 'blur' reads", "output", ...
};

// One member of "resources": the key is the name, the value the descriptor. Returns nullopt
// after recording errors in `c`; `refs` receives the `of` reference of a relative size.
[[nodiscard]] std::optional<ResourceDesc> readResource(const json::Node& member, json::Collector& c,
                                                       std::vector<NameRef>& refs);

}  // namespace fx::graph::detail
