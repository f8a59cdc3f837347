// Triangulating the planar polygons a chain declares as masks (docs/effect-format.md, "Chains").
#pragma once

#include <array>
#include <vector>

namespace fx {

using Vec3f = std::array<float, 3>;

// Ear clipping of a simple polygon (convex or not, either winding) lying in a plane, projected
// onto the plane of its largest Newell-normal axis. Appends x, y, z per vertex, 3 vertices a
// triangle, to `xyz`. False when the polygon has under 3 vertices, no area, or is not simple.
[[nodiscard]] bool triangulatePolygon(const std::vector<Vec3f>& polygon, std::vector<float>* xyz);

}  // namespace fx
