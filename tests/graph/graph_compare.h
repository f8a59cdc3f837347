// Field-by-field comparison of two Graphs, for checks that two readers of one file agree
// (graph::readGraphFast against the Document reader: tests/graph/test_graph_file_fast.cpp and the
// graph fuzzer). Every field of Graph, ResourceDesc, SizeSpec and PassDesc is compared, locations
// included; a new field belongs here too.
#pragma once

#include <string>
#include <tuple>

#include "engine/graph/graph.h"

namespace fx::graph::test {

inline auto locKey(const SourceLoc& l) { return std::tie(l.file, l.line, l.col); }

inline auto sizeKey(const SizeSpec& s) {
  return std::tuple_cat(std::tie(s.mode, s.scaleX, s.scaleY, s.width, s.height, s.relativeTo),
                        locKey(s.relativeLoc));
}

inline auto resourceKey(const ResourceDesc& r) {
  return std::tuple_cat(
      std::tie(r.name, r.format, r.history, r.imported, r.mips, r.levels, r.layers),
      sizeKey(r.size), locKey(r.loc));
}

inline auto passKey(const PassDesc& p) {
  return std::tuple_cat(
      std::tie(p.name, p.kind, p.effect, p.reads, p.writes, p.modifies, p.sideEffect, p.mode,
               p.modeReason, p.fused, p.fuseNote, p.tileNote),
      locKey(p.loc));
}

// "" when `a` and `b` are equal, else where they first differ ("passes[3]", "resources[0]", ...).
inline std::string graphDifference(const Graph& a, const Graph& b) {
  if (std::tie(a.file, a.viewportWidth, a.viewportHeight, a.outputs) !=
      std::tie(b.file, b.viewportWidth, b.viewportHeight, b.outputs))
    return "file, viewport or outputs";
  if (a.resources.size() != b.resources.size()) return "resource count";
  for (size_t i = 0; i < a.resources.size(); ++i)
    if (resourceKey(a.resources[i]) != resourceKey(b.resources[i]))
      return "resources[" + std::to_string(i) + "] (" + a.resources[i].name + ")";
  if (a.passes.size() != b.passes.size()) return "pass count";
  for (size_t i = 0; i < a.passes.size(); ++i)
    if (passKey(a.passes[i]) != passKey(b.passes[i]))
      return "passes[" + std::to_string(i) + "] (" + a.passes[i].name + ")";
  return "";
}

}  // namespace fx::graph::test
