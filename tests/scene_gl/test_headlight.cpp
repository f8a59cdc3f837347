// Lights that used to break the scene pass (issue 16): a point light at the eye over surfaces
// facing the camera (roughness 0 dielectric, roughness 0 metal, roughness 1), a light on a
// surface and a zero-intensity, zero-range light (tests/scene_gl/scenes/headlight.gltf). Every
// pixel is finite, and none saturates at fp16's 65504: with a 10 cd light 3 m away, the largest
// radiance the BRDF allows (its distribution is at most 3.9e5 at the roughness clamp) is about
// 400, except within a few millimetres of the light on the surface.
#include <cmath>

#include "tests/scene_gl/scene_gl_util.h"

TEST_CASE("headlight: a light at the eye, on a surface and at zero intensity stays finite") {
  const std::string scene =
      std::string(FXGRAPH_SOURCE_DIR) + "/tests/scene_gl/scenes/headlight.gltf";
  for (const auto& size : {std::pair{128, 64}, std::pair{97, 49}}) {
    auto f = fx::test::renderScene(scene, {"depth"}, size.first, size.second);
    REQUIRE_MESSAGE(f, fx::formatErrors(f.errors()));
    const fx::Image& c = f->color;
    size_t nonFinite = 0, saturated = 0, lit = 0;
    double brightest = 0.0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x)
        for (int k = 0; k < 3; ++k) {
          const float v = c.pixel(x, y)[k];
          nonFinite += std::isfinite(v) ? 0 : 1;
          saturated += v >= 65504.0f ? 1 : 0;
          lit += v > 0.0f ? 1 : 0;
          if (std::isfinite(v)) brightest = std::max(brightest, double(v));
        }
    MESSAGE(size.first, "x", size.second, ": brightest ", brightest, ", saturated ", saturated);
    CHECK(nonFinite == 0);
    // Only the pixel that holds the light on the surface may saturate (the inverse square law
    // has no bound there); the headlight's highlights never do.
    CHECK(saturated <= 3);
    CHECK(lit > size_t(c.width * c.height));  // the quads are lit, not black
  }
}
