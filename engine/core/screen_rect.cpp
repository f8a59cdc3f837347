#include "engine/core/screen_rect.h"

#include <algorithm>
#include <cmath>

namespace fx {
namespace {

struct Clip {
  double x, y, z, w;
};

Clip transform(const float* m, const float* p) {
  auto row = [&](int r) {
    return double(m[r]) * p[0] + double(m[4 + r]) * p[1] + double(m[8 + r]) * p[2] + m[12 + r];
  };
  return {row(0), row(1), row(2), row(3)};
}

// Signed distance to GL's near plane, z = -w: inside where >= 0.
double nearDistance(const Clip& c) { return c.z + c.w; }

Clip lerp(const Clip& a, const Clip& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t,
          a.w + (b.w - a.w) * t};
}

}  // namespace

PixelRect screenBounds(const float* xyz, size_t vertexCount, const float* viewProj, int width,
                       int height) {
  double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
  auto add = [&](const Clip& c) {
    // On the near plane w can still be 0 for a degenerate projection; such a point is skipped.
    if (!(c.w > 1e-12)) return;
    const double sx = (c.x / c.w * 0.5 + 0.5) * width, sy = (c.y / c.w * 0.5 + 0.5) * height;
    minX = std::min(minX, sx), maxX = std::max(maxX, sx);
    minY = std::min(minY, sy), maxY = std::max(maxY, sy);
  };
  for (size_t t = 0; t + 3 <= vertexCount; t += 3) {
    const Clip v[3] = {transform(viewProj, xyz + 3 * t), transform(viewProj, xyz + 3 * t + 3),
                       transform(viewProj, xyz + 3 * t + 6)};
    // Sutherland-Hodgman against the near plane: the kept vertices and the edge crossings.
    for (int i = 0; i < 3; ++i) {
      const Clip& a = v[i];
      const Clip& b = v[(i + 1) % 3];
      const double da = nearDistance(a), db = nearDistance(b);
      if (da >= 0) add(a);
      if ((da >= 0) != (db >= 0)) add(lerp(a, b, da / (da - db)));
    }
  }
  if (!(minX <= maxX) || !(minY <= maxY)) return {};
  const PixelRect r{int(std::clamp(std::floor(minX), 0.0, double(width))),
                    int(std::clamp(std::floor(minY), 0.0, double(height))),
                    int(std::clamp(std::ceil(maxX), 0.0, double(width))),
                    int(std::clamp(std::ceil(maxY), 0.0, double(height)))};
  return r.empty() ? PixelRect{} : r;
}

PixelRect growRect(const PixelRect& r, int by, int width, int height) {
  if (r.empty()) return {};
  return {std::max(0, r.x0 - by), std::max(0, r.y0 - by), std::min(width, r.x1 + by),
          std::min(height, r.y1 + by)};
}

PixelRect scaleRect(const PixelRect& r, int fromW, int fromH, int toW, int toH) {
  if (r.empty()) return {};
  if (fromW == toW && fromH == toH) return r;
  const double sx = double(toW) / fromW, sy = double(toH) / fromH;
  return {std::max(0, int(std::floor(r.x0 * sx)) - 1), std::max(0, int(std::floor(r.y0 * sy)) - 1),
          std::min(toW, int(std::ceil(r.x1 * sx)) + 1),
          std::min(toH, int(std::ceil(r.y1 * sy)) + 1)};
}

void boxTriangles(const float center[3], const float size[3], std::vector<float>* xyz) {
  // Corner k has bit 0 for +x, bit 1 for +y, bit 2 for +z.
  auto corner = [&](int k, int axis) {
    return center[axis] + ((k >> axis) & 1 ? 0.5f : -0.5f) * size[axis];
  };
  static const int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                   {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  xyz->clear();
  for (const auto& f : kFaces)
    for (int k : {f[0], f[1], f[2], f[0], f[2], f[3]})
      for (int axis = 0; axis < 3; ++axis) xyz->push_back(corner(k, axis));
}

}  // namespace fx
