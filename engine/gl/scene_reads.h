// Scene buffers that nothing renders: on an input image (no scene pass) a live pass that reads
// scene.depth, scene.velocity or scene.normal would read zeros. ChainRenderer refuses such a
// chain instead, at the first entry that reads each buffer (expansion gives the import that
// entry's location), as the executor refuses masks and areas without a scene. An Executor used
// directly (tests) may still provide the buffers as imports.
#pragma once

#include "engine/core/error.h"
#include "engine/graph/plan.h"

namespace fx::gl {

// One error (exec_scene_buffer_needs_scene) per scene buffer other than scene.color that a live
// effect pass of `plan` reads; empty when there is none.
[[nodiscard]] Errors sceneBuffersWithoutScene(const graph::Plan& plan);

}  // namespace fx::gl
