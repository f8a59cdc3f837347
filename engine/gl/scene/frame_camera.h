// The camera part of a frame's inputs (FrameInputs) from the scene's view of this frame and of
// the previous one: what effects read as fx_near, fx_far and the fx_* matrices
// (engine/effect/builtins.h). SceneRenderer::fillCamera uses it; tests set a known camera with it.
#pragma once

#include "engine/scene/scene_camera.h"

namespace fx::gl {

struct FrameInputs;

void setFrameCamera(const scene::SceneView& now, const scene::SceneView& before, FrameInputs& in);

}  // namespace fx::gl
