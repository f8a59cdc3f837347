#include "engine/core/polygon.h"

#include <algorithm>
#include <cmath>

#include "engine/core/limits.h"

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

// Newell's normal (robust for non-convex polygons), not normalised.
std::array<double, 3> newellNormal(const std::vector<Vec3f>& polygon) {
  std::array<double, 3> n = {0, 0, 0};
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec3f& a = polygon[i];
    const Vec3f& b = polygon[(i + 1) % polygon.size()];
    n[0] += (double(a[1]) - b[1]) * (double(a[2]) + b[2]);
    n[1] += (double(a[2]) - b[2]) * (double(a[0]) + b[0]);
    n[2] += (double(a[0]) - b[0]) * (double(a[1]) + b[1]);
  }
  return n;
}

// Every point within a 1e-4 fraction of the polygon's bounding-box diagonal of the plane through
// the centroid with the Newell normal: flat up to the float rounding of authored coordinates.
bool planar(const std::vector<Vec3f>& polygon, const std::array<double, 3>& normal) {
  const double len =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double centroid[3] = {0, 0, 0};
  for (const Vec3f& p : polygon)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], double(p[size_t(k)]));
      hi[k] = std::max(hi[k], double(p[size_t(k)]));
      centroid[k] += double(p[size_t(k)]) / double(polygon.size());
    }
  const double diagonal =
      std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  for (const Vec3f& p : polygon) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += (double(p[size_t(k)]) - centroid[k]) * normal[size_t(k)];
    if (std::fabs(d) / len > 1e-4 * diagonal) return false;
  }
  return true;
}

// Ear clipping over a circular doubly linked list: the search for the next ear continues from
// the last one instead of restarting, and each ear test costs one pass over what is left. The
// work counter bounds the whole, whatever the shape.
class EarClipper {
 public:
  explicit EarClipper(std::vector<P2> pts)
      : pts_(std::move(pts)), prev_(pts_.size()), next_(pts_.size()) {
    const size_t n = pts_.size();
    for (size_t i = 0; i < n; ++i) {
      prev_[i] = (i + n - 1) % n;
      next_[i] = (i + 1) % n;
    }
    left_ = n;
  }

  PolygonProblem run(std::vector<size_t>* tris) {
    size_t v = 0, misses = 0;
    while (left_ > 3) {
      if (work_ > limits::kMaskPolygonWork) return PolygonProblem::too_complex;
      if (isEar(v)) {
        tris->insert(tris->end(), {prev_[v], v, next_[v]});
        v = remove(v);
        misses = 0;
        continue;
      }
      v = next_[v];
      if (++misses < left_) continue;
      // No ear in a whole turn: drop a straight corner (a vertex on an edge), which covers no
      // area; else the polygon intersects itself.
      if (!removeStraightCorner(&v)) return PolygonProblem::degenerate;
      misses = 0;
    }
    if (cross(pts_[prev_[v]], pts_[v], pts_[next_[v]]) > 0)
      tris->insert(tris->end(), {prev_[v], v, next_[v]});
    return tris->empty() ? PolygonProblem::degenerate : PolygonProblem::none;
  }

 private:
  bool isEar(size_t b) {
    const size_t a = prev_[b], c = next_[b];
    if (cross(pts_[a], pts_[b], pts_[c]) <= 0) return false;  // reflex or degenerate corner
    work_ += left_;
    for (size_t j = next_[c]; j != a; j = next_[j])
      if (inTriangle(pts_[j], pts_[a], pts_[b], pts_[c])) return false;
    return true;
  }

  // Unlinks v; returns its successor.
  size_t remove(size_t v) {
    next_[prev_[v]] = next_[v];
    prev_[next_[v]] = prev_[v];
    --left_;
    return next_[v];
  }

  bool removeStraightCorner(size_t* v) {
    size_t k = *v;
    for (size_t i = 0; i < left_; ++i, k = next_[k])
      if (cross(pts_[prev_[k]], pts_[k], pts_[next_[k]]) == 0) {
        *v = remove(k);
        return true;
      }
    return false;
  }

  std::vector<P2> pts_;
  std::vector<size_t> prev_, next_;
  size_t left_ = 0;
  size_t work_ = 0;
};

}  // namespace

PolygonProblem triangulatePolygonChecked(const std::vector<Vec3f>& polygon,
                                         std::vector<float>* xyz) {
  const size_t n = polygon.size();
  if (n > size_t(limits::kMaskPolygonPoints)) return PolygonProblem::too_many_points;
  if (n < 3) return PolygonProblem::degenerate;
  const std::array<double, 3> normal = newellNormal(polygon);
  int drop = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(normal[size_t(k)]) > std::fabs(normal[size_t(drop)])) drop = k;
  if (!(std::fabs(normal[size_t(drop)]) > 1e-12)) return PolygonProblem::degenerate;
  if (!planar(polygon, normal)) return PolygonProblem::not_planar;
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  // Counter-clockwise in (u, v) when the normal's dropped component is positive.
  const bool flip = normal[size_t(drop)] < 0;
  std::vector<P2> pts(n);
  for (size_t i = 0; i < n; ++i)
    pts[i] = {polygon[i][size_t(u)],
              flip ? -double(polygon[i][size_t(v)]) : double(polygon[i][size_t(v)])};
  std::vector<size_t> tris;
  if (PolygonProblem p = EarClipper(std::move(pts)).run(&tris); p != PolygonProblem::none) return p;
  for (size_t i : tris)
    for (float c : polygon[i]) xyz->push_back(c);
  return PolygonProblem::none;
}

bool triangulatePolygon(const std::vector<Vec3f>& polygon, std::vector<float>* xyz) {
  return triangulatePolygonChecked(polygon, xyz) == PolygonProblem::none;
}

}  // namespace fx
