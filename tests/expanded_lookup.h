// Looking up an expanded chain's programs by name, for tests. The engine itself joins passes,
// programs and regions by id (engine/effect/program.h); tests name what they check.
#pragma once

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "engine/effect/program.h"
#include "engine/graph/plan.h"

namespace fx::test {

// The names of the graph's passes, in declaration order.
inline std::vector<std::string> passNames(const effect::ExpandedChain& c) {
  std::vector<std::string> names;
  for (const graph::PassDesc& p : c.graph.passes) names.push_back(p.name);
  return names;
}

// The graph pass named `name`; the test fails when there is none.
inline const graph::PassDesc& pass(const effect::ExpandedChain& c, const std::string& name) {
  for (const graph::PassDesc& p : c.graph.passes)
    if (p.name == name) return p;
  FAIL("no pass " << name);
  return c.graph.passes.front();
}

// The program of the pass named `pass`, or null. A pass fused into another (chain_fuse.h) is
// found as the fused program, whose name joins its members' with '+'.
inline const effect::PassProgram* findProgram(const effect::ExpandedChain& c,
                                              const std::string& pass) {
  for (const effect::PassProgram& p : c.programs) {
    const std::string name = "+" + p.pass + "+";
    if (p.pass == pass || name.find("+" + pass + "+") != std::string::npos) return &p;
  }
  return nullptr;
}

// The program of the pass named `pass` (as findProgram finds it); the test stops when there is
// none.
inline const effect::PassProgram& program(const effect::ExpandedChain& c, const std::string& pass) {
  const effect::PassProgram* p = findProgram(c, pass);
  REQUIRE_MESSAGE(p, pass);
  return *p;
}

// The chain's graph compiled with `options`; the test stops with the compiler's errors otherwise.
inline graph::Plan compiledPlan(const effect::ExpandedChain& c,
                                const graph::CompileOptions& options) {
  auto plan = graph::compile(c.graph, options);
  REQUIRE_MESSAGE(plan.ok(), errorText(plan));
  return std::move(plan.value());
}

// The names of the passes region `r` confines: its effect passes, or its composite.
inline std::vector<std::string> regionPasses(const effect::ExpandedChain& c, int r,
                                             bool composite = false) {
  std::vector<std::string> names;
  for (const effect::PassProgram& p : c.programs)
    if (p.region.index == r && p.composite == composite) names.push_back(p.pass);
  return names;
}

}  // namespace fx::test
