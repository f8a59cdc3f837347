// Not in scene_pass.h: the executor's header includes it, so it cannot see the Executor.
#include "engine/gl/scene_pass.h"

#include "engine/gl/executor.h"

namespace fx::gl {

void ScenePassRenderer::attach(Executor& executor, const graph::Plan& plan) {
  (void)plan;
  executor.setImport(graph::kSceneColor, 0);
  executor.setSceneRenderer(this);
}

}  // namespace fx::gl
