// Phase 5, lifetimes: the span of passes during which each live resource must exist.
//
// first and last are indices into Plan::passes (execution order) of the first and last live pass
// that reads, writes or modifies the resource: all its versions share one texture, so one
// lifetime spans them all. Culled passes do not extend a lifetime. Two kinds of resource
// outlive their users:
//   - history resources span the whole frame, from the first live pass to the last: the texture
//     written this frame is the one read next frame, so it may never be lent to anyone else;
//   - non-imported outputs extend to the last live pass: whoever consumes the frame's results
//     reads them after every pass has run, so no later pass may overwrite their texture.
// Culled resources keep first = last = -1.
#include <algorithm>

#include "engine/graph/compile_state.h"

namespace fx::graph::detail {

void computeLifetimes(const CompileState& s, Plan& plan) {
  int firstLive = -1, lastLive = -1;
  for (int i = 0; i < int(plan.passes.size()); ++i) {
    const PlanPass& pass = plan.passes[i];
    if (pass.culled) continue;
    if (firstLive < 0) firstLive = i;
    lastLive = i;
    auto touchOne = [&](PlanResource& res) {
      if (res.first < 0) res.first = i;
      res.last = i;
    };
    // A texture named whole uses each of its levels and layers (spanLeaves then spans them).
    auto touch = [&](int r) {
      PlanResource& res = plan.resources[r];
      touchOne(res);
      for (int k = 0; k < res.childCount(); ++k)
        touchOne(plan.resources[size_t(res.firstChild + k)]);
    };
    for (int r : pass.reads) touch(r);
    for (int r : pass.writes) touch(r);
    for (int r : pass.modifies) touch(r);
  }
  for (PlanResource& res : plan.resources)
    if (res.history && !res.culled) {
      res.first = firstLive;
      res.last = lastLive;
    }
  for (int r : s.outputs) {
    PlanResource& res = plan.resources[r];
    if (!res.imported && !res.culled) res.last = std::max(res.last, lastLive);
  }
}

}  // namespace fx::graph::detail
