// Plan look-ups by name. Linear: plans are small, and names are not unique keys in the hot path.
#include "engine/graph/plan.h"

namespace fx::graph {

int Plan::findResource(const std::string& name) const {
  for (int i = 0; i < int(resources.size()); ++i)
    if (resources[i].name == name) return i;
  return -1;
}

int Plan::findPass(const std::string& name) const {
  for (int i = 0; i < int(passes.size()); ++i)
    if (passes[i].name == name) return i;
  return -1;
}

}  // namespace fx::graph
