// Double-precision reference of effects/common/camera.glsl for a camera given by its parameters
// (eye, orientation, field of view or height, clip planes), not by matrices: linear depth is the
// inverse of GL's window depth in closed form, and positions are built from the eye and the
// camera's axes. The matrices a test gives the GPU (FrameInputs) come from the same parameters
// (glTF's projections, docs/shading.md).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace fx::ref {

using Vec3 = std::array<double, 3>;
using Mat4 = std::array<double, 16>;  // column-major: m[4 * column + row]

struct CameraParams {
  bool perspective = true;
  double yfov = 0.8;    // perspective: vertical field of view in radians
  double ymag = 2.0;    // orthographic: half the view's height
  double aspect = 1.0;  // width / height
  double znear = 0.1;
  double zfar = 100.0;  // 0: an infinite perspective (fx_far is then 1e6, like the engine's)
  Vec3 eye{0, 0, 0};
  // The camera's axes in world space (orthonormal): right (+x), up (+y) and back (+z; the camera
  // looks down -back).
  Vec3 right{1, 0, 0}, up{0, 1, 0}, back{0, 0, 1};
};

inline constexpr double kInfiniteFarValue = 1.0e6;

inline double farValue(const CameraParams& c) { return c.zfar > 0 ? c.zfar : kInfiniteFarValue; }

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }

// GL's projection of glTF 2.0 (section 3.10.3, "Projection Matrices"): P[column][row].
inline Mat4 projectionMatrix(const CameraParams& c) {
  Mat4 p{};
  const double n = c.znear, f = c.zfar;
  if (c.perspective) {
    const double t = std::tan(0.5 * c.yfov);
    p[0] = 1.0 / (c.aspect * t);
    p[5] = 1.0 / t;
    p[11] = -1.0;
    if (f > 0) {
      p[10] = (f + n) / (n - f);
      p[14] = 2.0 * f * n / (n - f);
    } else {
      p[10] = -1.0;
      p[14] = -2.0 * n;
    }
  } else {
    p[0] = 1.0 / (c.ymag * c.aspect);
    p[5] = 1.0 / c.ymag;
    p[10] = 2.0 / (n - f);
    p[14] = (f + n) / (n - f);
    p[15] = 1.0;
  }
  return p;
}

// World to view: the rows are the camera's axes, then minus the eye in those axes.
inline Mat4 viewMatrix(const CameraParams& c) {
  const Vec3* axes[3] = {&c.right, &c.up, &c.back};
  Mat4 v{};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) v[size_t(4 * k + r)] = (*axes[r])[size_t(k)];
    v[size_t(12 + r)] = -dot(*axes[r], c.eye);
  }
  v[15] = 1.0;
  return v;
}

// The camera's world matrix: its axes as columns, the eye as translation.
inline Mat4 inverseViewMatrix(const CameraParams& c) {
  Mat4 m{};
  const Vec3* axes[3] = {&c.right, &c.up, &c.back};
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) m[size_t(4 * k + r)] = (*axes[k])[size_t(r)];
  for (int r = 0; r < 3; ++r) m[size_t(12 + r)] = c.eye[size_t(r)];
  m[15] = 1.0;
  return m;
}

// The inverse projection in closed form: x and y scale back, and (z, w) of clip space solve for
// view z.
inline Mat4 inverseProjectionMatrix(const CameraParams& c) {
  const Mat4 p = projectionMatrix(c);
  Mat4 q{};
  q[0] = 1.0 / p[0];
  q[5] = 1.0 / p[5];
  if (c.perspective) {
    // clip z = P22 z + P32 w, clip w = -z: z = -cw, w = (cz + P22 cw) / P32.
    q[14] = -1.0;
    q[11] = 1.0 / p[14];
    q[15] = p[10] / p[14];
  } else {
    q[10] = 1.0 / p[10];
    q[14] = -p[14] / p[10];
    q[15] = 1.0;
  }
  return q;
}

inline Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[size_t(4 * k + row)] * b[size_t(4 * col + k)];
      m[size_t(4 * col + row)] = s;
    }
  return m;
}

// Window depth d in [0, 1] of a point at view distance z (along the view axis).
inline double windowDepth(const CameraParams& c, double z) {
  const double n = c.znear, f = c.zfar;
  if (!c.perspective) return (z - n) / (f - n);
  if (f <= 0) return 0.5 * (1.0 - 2.0 * n / z) + 0.5;
  const double ndc = ((f + n) - 2.0 * f * n / z) / (f - n);
  return 0.5 * ndc + 0.5;
}

// fx_linear_depth: the inverse of windowDepth, fx_far for the sky (d >= 1 or not a number).
inline double linearDepth(const CameraParams& c, double d) {
  if (!(d < 1.0)) return farValue(c);
  d = std::max(d, 0.0);
  const double n = c.znear, f = c.zfar, ndc = 2.0 * d - 1.0;
  if (!c.perspective) return n + d * (f - n);
  if (f <= 0) return 2.0 * n / (1.0 - ndc);
  return 2.0 * f * n / ((f + n) - ndc * (f - n));
}

// The half-extents of the view at view distance 1 (perspective) or at any distance (ortho).
inline double halfHeight(const CameraParams& c) {
  return c.perspective ? std::tan(0.5 * c.yfov) : c.ymag;
}

// fx_view_position: x and y from the frustum's extent at that distance.
inline Vec3 viewPosition(const CameraParams& c, double u, double v, double d) {
  const double z = linearDepth(c, d);
  const double s = c.perspective ? z : 1.0;
  const double hy = halfHeight(c) * s, hx = hy * c.aspect;
  return {(2.0 * u - 1.0) * hx, (2.0 * v - 1.0) * hy, -z};
}

inline Vec3 toWorld(const CameraParams& c, const Vec3& view) {
  return add(c.eye,
             add(scale(c.right, view[0]), add(scale(c.up, view[1]), scale(c.back, view[2]))));
}

inline Vec3 worldPosition(const CameraParams& c, double u, double v, double d) {
  return toWorld(c, viewPosition(c, u, v, d));
}

// fx_view_ray: through uv from the eye, or along -back for an orthographic camera.
inline Vec3 viewRay(const CameraParams& c, double u, double v) {
  if (!c.perspective) return scale(c.back, -1.0);
  const double hy = halfHeight(c), hx = hy * c.aspect;
  const Vec3 dir = {(2.0 * u - 1.0) * hx, (2.0 * v - 1.0) * hy, -1.0};
  const Vec3 w = add(scale(c.right, dir[0]), add(scale(c.up, dir[1]), scale(c.back, dir[2])));
  return scale(w, 1.0 / length(w));
}

// fx_view_distance: from the eye (perspective) or the camera's plane (orthographic).
inline double viewDistance(const CameraParams& c, double u, double v, double d) {
  const Vec3 p = viewPosition(c, u, v, d);
  return c.perspective ? length(p) : -p[2];
}

// fx_prev_uv of a world point under a camera `prev`: its uv on that camera's screen.
inline std::array<double, 2> screenUv(const CameraParams& prev, const Vec3& world) {
  const Vec3 rel = {world[0] - prev.eye[0], world[1] - prev.eye[1], world[2] - prev.eye[2]};
  const double x = dot(rel, prev.right), y = dot(rel, prev.up), z = -dot(rel, prev.back);
  const double s = prev.perspective ? z : 1.0;
  const double hy = halfHeight(prev) * s, hx = hy * prev.aspect;
  return {0.5 * x / hx + 0.5, 0.5 * y / hy + 0.5};
}

}  // namespace fx::ref
