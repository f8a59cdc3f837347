#include "engine/core/polygon.h"

#include <cmath>

namespace fx {
namespace {

struct P2 {
  double x, y;
};

double cross(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Inside or on the edges of the counter-clockwise triangle abc.
bool inTriangle(const P2& p, const P2& a, const P2& b, const P2& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

bool triangulatePolygon(const std::vector<Vec3f>& polygon, std::vector<float>* xyz) {
  const size_t n = polygon.size();
  if (n < 3) return false;
  double normal[3] = {0, 0, 0};  // Newell's method: robust for non-convex polygons
  for (size_t i = 0; i < n; ++i) {
    const Vec3f& a = polygon[i];
    const Vec3f& b = polygon[(i + 1) % n];
    normal[0] += (double(a[1]) - b[1]) * (double(a[2]) + b[2]);
    normal[1] += (double(a[2]) - b[2]) * (double(a[0]) + b[0]);
    normal[2] += (double(a[0]) - b[0]) * (double(a[1]) + b[1]);
  }
  int drop = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(normal[k]) > std::fabs(normal[drop])) drop = k;
  if (!(std::fabs(normal[drop]) > 1e-12)) return false;
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  // Counter-clockwise in (u, v) when the normal's dropped component is positive.
  const bool flip = normal[drop] < 0;
  std::vector<P2> pts(n);
  for (size_t i = 0; i < n; ++i)
    pts[i] = {polygon[i][size_t(u)],
              flip ? -double(polygon[i][size_t(v)]) : double(polygon[i][size_t(v)])};

  std::vector<size_t> left(n);
  for (size_t i = 0; i < n; ++i) left[i] = i;
  std::vector<size_t> tris;
  while (left.size() > 3) {
    bool clipped = false;
    for (size_t k = 0; k < left.size() && !clipped; ++k) {
      const size_t ia = left[(k + left.size() - 1) % left.size()], ib = left[k],
                   ic = left[(k + 1) % left.size()];
      if (cross(pts[ia], pts[ib], pts[ic]) <= 0) continue;  // reflex or degenerate corner
      bool ear = true;
      for (size_t j : left)
        if (j != ia && j != ib && j != ic && inTriangle(pts[j], pts[ia], pts[ib], pts[ic]))
          ear = false;
      if (!ear) continue;
      tris.insert(tris.end(), {ia, ib, ic});
      left.erase(left.begin() + long(k));
      clipped = true;
    }
    // No ear: drop a straight corner (a vertex on an edge), which covers no area; else the
    // polygon intersects itself.
    for (size_t k = 0; k < left.size() && !clipped; ++k) {
      const size_t ia = left[(k + left.size() - 1) % left.size()], ic = left[(k + 1) % left.size()];
      if (cross(pts[ia], pts[left[k]], pts[ic]) == 0) {
        left.erase(left.begin() + long(k));
        clipped = true;
      }
    }
    if (!clipped) return false;
  }
  if (cross(pts[left[0]], pts[left[1]], pts[left[2]]) > 0)
    tris.insert(tris.end(), {left[0], left[1], left[2]});
  if (tris.empty()) return false;
  for (size_t i : tris)
    for (float c : polygon[i]) xyz->push_back(c);
  return true;
}

}  // namespace fx
