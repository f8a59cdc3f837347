// Double-precision CPU reference of the edge effect (effects/edge): luma edges (Sobel, Scharr)
// on display-referred luma and geometry edges from depth and normal buffers.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "tests/reference/blur.h"
#include "tests/reference/color.h"

namespace fx::ref {

struct EdgeParams {
  bool scharr = false, luma = true;
  double threshold = 0.05, softness = 0.1;
  std::array<double, 3> color = {0, 0, 0};
  double image = 1.0;
  bool geometry = false;
  double depthThreshold = 0.02, creaseAngle = 30.0;
  double nearPlane = 0.1, farPlane = 100.0;
};

inline double edgeSmoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Luminance through x / (1 + x) and the sRGB OETF; negative luminance counts as 0.
inline double displayLuma(double luminance) {
  const double l = std::clamp(luminance, 0.0, kHalfMax);
  const double v = l / (1.0 + l);
  return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

// The luminance of a pixel, clamp-to-edge; NaN or Inf where a channel is.
inline double luminanceAt(const ImageD& in, int x, int y) {
  return luminance({in.clamped(x, y, 0), in.clamped(x, y, 1), in.clamped(x, y, 2)});
}

// Normalised Sobel / Scharr gradient magnitude; non-finite neighbours count as the centre.
inline double lumaGradient(const ImageD& in, int x, int y, bool scharr) {
  const double centre = displayLuma(luminanceAt(in, x, y));
  double l[9];
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const double lum = luminanceAt(in, x + dx, y + dy);
      l[(dy + 1) * 3 + dx + 1] = std::isfinite(lum) ? displayLuma(lum) : centre;
    }
  const double side = scharr ? 3.0 : 1.0, mid = scharr ? 10.0 : 2.0;
  const double gx = side * (l[2] - l[0]) + mid * (l[5] - l[3]) + side * (l[8] - l[6]);
  const double gy = side * (l[6] - l[0]) + mid * (l[7] - l[1]) + side * (l[8] - l[2]);
  return std::hypot(gx, gy) / (2.0 * side + mid);
}

// Geometry strength: `depth` holds window depth in channel 0, `normal` unit normals in xyz and
// coverage in w (docs/shading.md).
inline double geometryEdge(const ImageD& depth, const ImageD& normal, int x, int y,
                           const EdgeParams& p) {
  auto z = [&](int u, int v) {
    double d = depth.clamped(u, v, 0);
    if (!std::isfinite(d)) d = 1.0;
    d = std::clamp(d, 0.0, 1.0);
    return p.nearPlane * p.farPlane / (p.farPlane - d * (p.farPlane - p.nearPlane));
  };
  auto covered = [&](int u, int v) {
    bool ok = normal.clamped(u, v, 3) > 0.5;
    for (int c = 0; c < 3; ++c) ok = ok && std::isfinite(normal.clamped(u, v, c));
    return ok;
  };
  const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  // Silhouette: the nearer-side second difference of 1/z, relative to this pixel's 1/z.
  const double wc = 1.0 / z(x, y);
  double jump = 0.0, turn = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    const int* o = nb[2 * axis];
    const double wm = 1.0 / z(x - o[0], y - o[1]), wp = 1.0 / z(x + o[0], y + o[1]);
    jump = std::max(jump, (2.0 * wc - wm - wp) / wc);
  }
  for (const auto& o : nb) {
    if (covered(x, y) && covered(x + o[0], y + o[1])) {
      double dot = 0.0;
      for (int c = 0; c < 3; ++c)
        dot += normal.clamped(x, y, c) * normal.clamped(x + o[0], y + o[1], c);
      turn = std::max(turn, 1.0 - dot);
    }
  }
  const double rad = kPi / 180.0;
  const double at = 1.0 - std::cos(p.creaseAngle * rad);
  const double full = 1.0 - std::cos(std::min(2.0 * p.creaseAngle, 180.0) * rad);
  return std::max(edgeSmoothstep(p.depthThreshold, 2.0 * p.depthThreshold, jump),
                  edgeSmoothstep(at, std::max(full, at + 1e-6), turn));
}

// The edge effect; `depth` and `normal` are read only with p.geometry. fp16: the geometry
// strength is stored as r16f (round toward zero) before the edge pass reads it.
inline ImageD edge(const ImageD& in, const EdgeParams& p, const ImageD* depth = nullptr,
                   const ImageD* normal = nullptr, bool fp16 = false) {
  ImageD out = in;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      if (!std::isfinite(in.at(x, y, 0)) || !std::isfinite(in.at(x, y, 1)) ||
          !std::isfinite(in.at(x, y, 2)))
        continue;
      double e = 0.0;
      if (p.luma) {
        const double g = lumaGradient(in, x, y, p.scharr);
        e = p.softness > 0.0 ? std::clamp((g - p.threshold) / p.softness, 0.0, 1.0)
                             : (g >= p.threshold ? 1.0 : 0.0);
      }
      if (p.geometry) {
        double ge = geometryEdge(*depth, *normal, x, y, p);
        if (fp16) ge = fp16rtz(ge);
        e = std::max(e, ge);
      }
      for (int c = 0; c < 3; ++c)
        out.at(x, y, c) = in.at(x, y, c) * p.image * (1.0 - e) + p.color[size_t(c)] * e;
    }
  return out;
}

}  // namespace fx::ref
