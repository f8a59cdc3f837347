// Running a compiled plan on a test image: the executor tests that read textures back after a
// frame start this way.
#pragma once

#include <doctest/doctest.h>

#include "engine/core/image.h"
#include "engine/effect/program.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"

namespace fx::test {

// Imports `image` as the scene colour (rgba16f), prepares `plan` and runs `frames` frames.
inline void runOnImage(gl::Executor& ex, const graph::Plan& plan,
                       const effect::ExpandedChain& chain, const Image& image, int frames = 1) {
  ex.setImportImage(graph::kSceneColor, image, graph::Format::rgba16f);
  REQUIRE(ex.prepare(plan, chain).ok());
  for (int f = 0; f < frames; ++f) ex.runFrame({});
}

}  // namespace fx::test
