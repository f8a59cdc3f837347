#include "engine/gl/scene_reads.h"

#include <algorithm>
#include <vector>

#include "engine/core/error_ids.h"

namespace fx::gl {

Errors sceneBuffersWithoutScene(const graph::Plan& plan) {
  Errors errors;
  std::vector<int> reported;
  for (const graph::PlanPass& pp : plan.passes) {
    if (pp.culled || pp.kind == graph::PassKind::scene || pp.kind == graph::PassKind::mask)
      continue;
    for (int r : pp.reads) {
      const graph::PlanResource& res = plan.resources[size_t(r)];
      if (res.name != graph::kSceneDepth && res.name != graph::kSceneVelocity &&
          res.name != graph::kSceneNormal)
        continue;
      if (std::find(reported.begin(), reported.end(), r) != reported.end()) continue;
      reported.push_back(r);
      errors.push_back(makeError(ErrorId::exec_scene_buffer_needs_scene, res.loc,
                                 "'" + pp.effect + "' reads " + res.name +
                                     ", which only a scene renders: pass --scene or set "
                                     "\"scene\" in the chain"));
    }
  }
  return errors;
}

}  // namespace fx::gl
