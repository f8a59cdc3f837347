// Screen bounds of world geometry (engine/core/screen_rect.h) and polygon triangulation
// (engine/core/polygon.h): the math behind masked passes' bounds and chain masks.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/core/polygon.h"
#include "engine/core/screen_rect.h"

using fx::PixelRect;

namespace {

// A GL perspective (column-major) looking down -z from the origin: 90 degrees, aspect 1.
void perspective(float* m, float n = 0.1f, float f = 100.0f) {
  for (int i = 0; i < 16; ++i) m[i] = 0;
  m[0] = 1, m[5] = 1;
  m[10] = -(f + n) / (f - n), m[11] = -1;
  m[14] = -2 * f * n / (f - n);
}

double area(const std::vector<float>& xyz) {
  double a = 0;
  for (size_t t = 0; t + 9 <= xyz.size(); t += 9) {
    const double ux = xyz[t + 3] - xyz[t], uy = xyz[t + 4] - xyz[t + 1];
    const double vx = xyz[t + 6] - xyz[t], vy = xyz[t + 7] - xyz[t + 1];
    a += std::fabs(ux * vy - uy * vx) / 2;
  }
  return a;
}

}  // namespace

TEST_CASE("screen rect: a square in front of the camera maps to its pixels") {
  float vp[16];
  perspective(vp);
  // x, y in [-1, 1] at z = -2 is NDC [-0.5, 0.5]: pixels 25..75 of 100.
  const float quad[] = {-1, -1, -2, 1, -1, -2, 1, 1, -2, -1, -1, -2, 1, 1, -2, -1, 1, -2};
  CHECK(fx::screenBounds(quad, 6, vp, 100, 100) == PixelRect{25, 25, 75, 75});
  // Partly off screen: clamped to the viewport.
  const float wide[] = {-8, -1, -2, 1, -1, -2, 1, 1, -2};
  CHECK(fx::screenBounds(wide, 3, vp, 100, 100) == PixelRect{0, 25, 75, 75});
}

TEST_CASE("screen rect: geometry behind the camera adds nothing, crossing it is clipped") {
  float vp[16];
  perspective(vp);
  const float behind[] = {-1, -1, 2, 1, -1, 2, 0, 1, 2};
  CHECK(fx::screenBounds(behind, 3, vp, 100, 100).empty());
  // A floor triangle from behind the camera to z = -10 below the eye: the part in front
  // reaches the bottom edge of the screen, never wraps to the top.
  const float floor[] = {-1, -1, 5, 1, -1, 5, 0, -1, -10};
  const PixelRect r = fx::screenBounds(floor, 3, vp, 100, 100);
  CHECK(r.y0 == 0);
  CHECK(r.y1 <= 50);
  CHECK_FALSE(r.empty());
}

TEST_CASE("screen rect: grow and scale round outward and clamp") {
  const PixelRect r{10, 20, 30, 40};
  CHECK(fx::growRect(r, 5, 100, 100) == PixelRect{5, 15, 35, 45});
  CHECK(fx::growRect(r, 50, 100, 100) == PixelRect{0, 0, 80, 90});
  CHECK(fx::growRect({}, 5, 100, 100).empty());
  CHECK(fx::scaleRect(r, 100, 100, 100, 100) == r);
  // Half size: 5..15 x 10..20, plus a texel for bilinear reads.
  CHECK(fx::scaleRect(r, 100, 100, 50, 50) == PixelRect{4, 9, 16, 21});
  CHECK(fx::scaleRect({11, 21, 31, 41}, 100, 100, 50, 50) == PixelRect{4, 9, 17, 22});
  CHECK(fx::scaleRect({0, 0, 100, 100}, 100, 100, 1, 1) == PixelRect{0, 0, 1, 1});
}

TEST_CASE("screen rect: a box's 12 triangles cover its 8 corners") {
  const float c[3] = {1, 2, 3}, s[3] = {2, 4, 6};
  std::vector<float> xyz;
  fx::boxTriangles(c, s, &xyz);
  REQUIRE(xyz.size() == 12 * 9);
  for (size_t i = 0; i < xyz.size(); i += 3) {
    CHECK(std::fabs(xyz[i] - 1) == doctest::Approx(1));
    CHECK(std::fabs(xyz[i + 1] - 2) == doctest::Approx(2));
    CHECK(std::fabs(xyz[i + 2] - 3) == doctest::Approx(3));
  }
}

TEST_CASE("polygon: convex, concave, clockwise and tilted polygons keep their area") {
  std::vector<float> xyz;
  REQUIRE(fx::triangulatePolygon({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, &xyz));
  CHECK(xyz.size() == 2 * 9);
  CHECK(area(xyz) == doctest::Approx(4));
  // An L (area 3) in either winding.
  const std::vector<fx::Vec3f> l = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0},
                                    {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  xyz.clear();
  REQUIRE(fx::triangulatePolygon(l, &xyz));
  CHECK(xyz.size() == 4 * 9);
  CHECK(area(xyz) == doctest::Approx(3));
  xyz.clear();
  REQUIRE(fx::triangulatePolygon({l.rbegin(), l.rend()}, &xyz));
  CHECK(area(xyz) == doctest::Approx(3));
  // A vertex in the middle of an edge adds no triangle of zero area.
  xyz.clear();
  REQUIRE(fx::triangulatePolygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, &xyz));
  CHECK(area(xyz) == doctest::Approx(4));
  // In the plane x = 3: projected onto y, z.
  xyz.clear();
  REQUIRE(fx::triangulatePolygon({{3, 0, 0}, {3, 1, 0}, {3, 1, 1}}, &xyz));
  CHECK(xyz.size() == 9);
}

TEST_CASE("polygon: too few points, a line and a bow tie are refused") {
  std::vector<float> xyz;
  CHECK_FALSE(fx::triangulatePolygon({{0, 0, 0}, {1, 0, 0}}, &xyz));
  CHECK_FALSE(fx::triangulatePolygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, &xyz));
  CHECK_FALSE(fx::triangulatePolygon({{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}, &xyz));
}
