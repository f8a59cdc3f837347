#include <doctest/doctest.h>

#include "engine/effect/compute_shape.h"

using fx::effect::ComputeShape;
using fx::effect::parseComputeShape;

TEST_CASE("compute shapes parse as GXxGY[xP] and name themselves the same way") {
  CHECK(parseComputeShape("16x16") == ComputeShape{16, 16, 1});
  CHECK(parseComputeShape("32x8x2") == ComputeShape{32, 8, 2});
  CHECK(parseComputeShape("1024x1") == ComputeShape{1024, 1, 1});
  for (const char* bad : {"", "16", "16x", "16x16x", "16x16x2x", "0x8", "8x0", "33x32", "8x8x0",
                          "8x8x9", "-8x8", "8x8 ", "axb"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parseComputeShape(bad).has_value());
  }
  for (const char* text : {"8x8", "32x8x2", "16x16x4"})
    CHECK(fx::effect::computeShapeName(*parseComputeShape(text)) == text);
  const ComputeShape s{32, 8, 2};
  CHECK(s.groupsX(3840) == 60);
  CHECK(s.groupsX(65) == 2);
  CHECK(s.groupsY(2160) == 270);
  CHECK(s.groupsY(1) == 1);
}
