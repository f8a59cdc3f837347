// Triangulating the planar polygons a chain declares as masks (docs/effect-format.md, "Chains").
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace fx {

using Vec3f = std::array<float, 3>;

// Why a polygon was not triangulated.
enum class PolygonProblem : uint8_t {
  none,
  degenerate,       // under 3 vertices, no area, or not simple
  too_many_points,  // more than limits::kMaskPolygonPoints
  not_planar,       // a point lies off the polygon's plane (docs/masks.md: masks are planar)
  too_complex,      // ear clipping took more than limits::kMaskPolygonWork ear tests
};

// Ear clipping of a simple polygon (convex or not, either winding) lying in a plane, projected
// onto the plane of its largest Newell-normal axis. Appends x, y, z per vertex, 3 vertices a
// triangle, to `xyz` (only on success). The point count and the work are bounded
// (engine/core/limits.h), so a hostile polygon costs an error, not minutes.
[[nodiscard]] PolygonProblem triangulatePolygonChecked(const std::vector<Vec3f>& polygon,
                                                       std::vector<float>* xyz);

// The same, true on success; the reason is dropped.
[[nodiscard]] bool triangulatePolygon(const std::vector<Vec3f>& polygon, std::vector<float>* xyz);

}  // namespace fx
