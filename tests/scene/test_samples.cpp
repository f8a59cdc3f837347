#include <doctest/doctest.h>

#include "engine/scene/scene.h"

TEST_CASE("scene: Box loads") {
  auto s =
      fx::scene::loadGltf(std::string(FXGRAPH_SOURCE_DIR) + "/../shared/gltf-samples/Box/Box.gltf");
  REQUIRE_MESSAGE(s.ok(), fx::errorText(s));
}
