// Phase 4, cull: find the passes and resources the frame needs.
//
// A pass is live when a graph output or a side-effect pass can be reached from it along
// "makes a version that is read or modified by". The walk goes backwards from the roots (the
// makers of the outputs' last versions, and every side-effect pass) through each live pass's
// reads and modifies to the makers of the versions they see. History
// reads count: a live reader of a history resource keeps its writer alive, so next frame's value
// exists. A pass whose results nothing live reads is culled, and so, transitively, is everything
// that fed only it. Culled passes stay in the plan, flagged.
//
// A resource is live when a live pass reads or writes it. Everything else (touched only by culled
// passes, or by none) is flagged culled and gets neither a lifetime nor a physical texture.
#include "engine/graph/compile_state.h"

namespace fx::graph::detail {

void cull(CompileState& s) {
  const int n = s.passCount();
  s.passLive.assign(n, 0);
  s.resourceLive.assign(s.resourceCount(), 0);

  std::vector<int> work;
  work.reserve(n);
  auto keep = [&](int p) {
    if (p >= 0 && !s.passLive[p]) {
      s.passLive[p] = 1;
      work.push_back(p);
    }
  };
  for (int r : s.outputs) keep(s.lastProducer(r));
  for (int p = 0; p < n; ++p)
    if (s.graph->passes[p].sideEffect) keep(p);
  while (!work.empty()) {
    int p = work.back();
    work.pop_back();
    for (int r : s.passReads[p]) keep(s.producerFor(r, p));
    for (int r : s.passModifies[p]) keep(s.producerFor(r, p));
  }

  for (int p = 0; p < n; ++p) {
    if (!s.passLive[p]) continue;
    for (int r : s.passReads[p]) s.resourceLive[r] = 1;
    for (int r : s.passWrites[p]) s.resourceLive[r] = 1;
    for (int r : s.passModifies[p]) s.resourceLive[r] = 1;
  }
  // A texture with levels or layers is live when one of them is: the phases name only those.
  if (s.subresourced)
    for (int r = 0; r < s.resourceCount(); ++r)
      for (int k = 0; k < s.leafCount(r); ++k)
        s.resourceLive[r] |= s.resourceLive[size_t(s.firstLeaf[size_t(r)] + k)];
}

}  // namespace fx::graph::detail
