// Looking up an expanded chain's programs by name, for tests. The engine itself joins passes,
// programs and regions by id (engine/effect/program.h); tests name what they check.
#pragma once

#include <string>
#include <vector>

#include "engine/effect/program.h"

namespace fx::test {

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

// The names of the passes region `r` confines: its effect passes, or its composite.
inline std::vector<std::string> regionPasses(const effect::ExpandedChain& c, int r,
                                             bool composite = false) {
  std::vector<std::string> names;
  for (const effect::PassProgram& p : c.programs)
    if (p.region.index == r && p.composite == composite) names.push_back(p.pass);
  return names;
}

}  // namespace fx::test
