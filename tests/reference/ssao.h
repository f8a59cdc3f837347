// Double-precision reference of effects/ssao: the GTAO estimate (Jimenez, Wu, Pesce and Jarabo,
// "Practical Real-Time Strategies for Accurate Indirect Occlusion", SIGGRAPH 2016), its
// depth-aware denoise and the multiplication into the colour, step for step as the GLSL does
// them, for a camera given by its parameters (tests/reference/camera.h). Images are in GL order
// (row 0 at the bottom, as the shaders index them): depth holds window depth in channel 0,
// normal world-space unit normals with w = 1 on geometry.
//
// The result is returned as bounds [lo, hi] (equal today: samples are placed exactly and read
// depth bilinearly, so nothing rounds to a pixel), which the denoise and the power keep.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "tests/reference/blur.h"
#include "tests/reference/camera.h"

namespace fx::ref {

struct SsaoParams {
  double radius = 0.5, falloff = 0.6, strength = 1.0;
  int slices = 3, steps = 4;  // quality medium
  int maxRadiusPx = 64;
  int denoise = 3;
  bool half = false;  // resolution half (ssaoHalfVisibility)
};

// Four blue-noise values in (0, 1) at GL pixel (x, y): fx_blue_noise.
using SsaoNoise = std::function<std::array<double, 4>(int x, int y)>;

struct SsaoResult {
  ImageD lo, hi;  // channel 0: visibility bounds; 1: linear depth
};

namespace ssao_detail {

constexpr double kPi = 3.14159265358979323846;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline bool finite(double v) { return std::isfinite(v); }

struct Ctx {
  const CameraParams& cam;
  const ImageD& depth;
  const ImageD& normal;
  const SsaoParams& p;
};

// GL's bilinear filter of channel 0 at pixel position (qx, qy), clamped to the edge.
inline double bilinear(const ImageD& img, double qx, double qy) {
  const double fx = qx - 0.5, fy = qy - 0.5;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const double ax = fx - x0, ay = fy - y0;
  return (1 - ay) * ((1 - ax) * img.clamped(x0, y0, 0) + ax * img.clamped(x0 + 1, y0, 0)) +
         ay * ((1 - ax) * img.clamped(x0, y0 + 1, 0) + ax * img.clamped(x0 + 1, y0 + 1, 0));
}

// ssao_point: the surface at pixel position (qx, qy), depth filtered bilinearly.
inline Vec3 point(const Ctx& c, double qx, double qy) {
  return viewPosition(c.cam, qx / c.depth.width, qy / c.depth.height, bilinear(c.depth, qx, qy));
}

// One side's horizon cosine (ssao_horizon).
inline double horizon(const Ctx& c, double cx, double cy, const Vec3& pos, const Vec3& v, double ox,
                      double oy, double rpx, double jitter, double low) {
  const double range = c.p.falloff * c.p.radius, from = c.p.radius - range;
  double h = low;
  for (int j = 0; j < c.p.steps; ++j) {
    const double s = (j + jitter) / c.p.steps, len = 1.0 + s * s * (rpx - 1.0);
    const double qx = cx + ox * len, qy = cy + oy * len;
    if (qx < 0.5 || qy < 0.5 || qx > c.depth.width - 0.5 || qy > c.depth.height - 0.5) break;
    const Vec3 delta = sub(point(c, qx, qy), pos);
    const double dist = length(delta);
    if (!(dist > 0.0)) continue;
    double w = std::clamp((c.p.radius - dist) / range, 0.0, 1.0);
    if (dist <= from) w = 1.0;
    h = std::max(h, low + (dot(delta, v) / dist - low) * w);
  }
  return h;
}

// ssao_screen_direction: the unit pixel direction in which pos + t dir moves on screen.
inline std::array<double, 2> screenDirection(const Ctx& c, const Vec3& pos, const Vec3& dir) {
  const double w = c.cam.perspective ? -pos[2] : 1.0, dw = c.cam.perspective ? -dir[2] : 0.0;
  const double hy = halfHeight(c.cam), hx = hy * c.cam.aspect;
  const double dx = (dir[0] * w - pos[0] * dw) / hx * c.depth.width;
  const double dy = (dir[1] * w - pos[1] * dw) / hy * c.depth.height;
  const double len = std::hypot(dx, dy);
  return len > 0.0 ? std::array<double, 2>{dx / len, dy / len} : std::array<double, 2>{1.0, 0.0};
}

inline double arcPair(double nang, double cosN, double cPos, double cNeg) {
  const double half = 0.5 * kPi;
  const double hPos = nang + std::clamp(std::acos(std::clamp(cPos, -1.0, 1.0)) - nang, -half, half);
  const double hNeg =
      nang + std::clamp(-std::acos(std::clamp(cNeg, -1.0, 1.0)) - nang, -half, half);
  const double sinN = std::sin(nang);
  return 0.25 * (cosN + 2.0 * hPos * sinN - std::cos(2.0 * hPos - nang)) +
         0.25 * (cosN + 2.0 * hNeg * sinN - std::cos(2.0 * hNeg - nang));
}

// The view-space normal (rows of the view matrix are the camera's axes), or v.
inline Vec3 viewNormal(const Ctx& c, int x, int y, const Vec3& v) {
  const Vec3 n = {c.normal.at(x, y, 0), c.normal.at(x, y, 1), c.normal.at(x, y, 2)};
  const Vec3 nv = {dot(n, c.cam.right), dot(n, c.cam.up), dot(n, c.cam.back)};
  const double len = length(nv);
  if (!(c.normal.at(x, y, 3) == 1.0) || !finite(len) || !(len > 1e-6)) return v;
  return scale(nv, 1.0 / len);
}

// The visibility at GL pixel (x, y) (gtao.glsl's effect), with the blue noise of texel (nx, ny):
// the pixel's own at full resolution, the half-resolution texel's at half.
inline double pixel(const Ctx& c, const SsaoNoise& noise, int x, int y, int nx, int ny) {
  const double d = c.depth.at(x, y, 0);
  if (!(d < 1.0)) return 1.0;
  const Vec3 pos = viewPosition(c.cam, (x + 0.5) / c.depth.width, (y + 0.5) / c.depth.height, d);
  const double z = linearDepth(c.cam, d);
  const Vec3 v = c.cam.perspective ? scale(pos, -1.0 / length(pos)) : Vec3{0, 0, 1};
  const Vec3 n = viewNormal(c, x, y, v);
  const double clipW = c.cam.perspective ? z : 1.0;
  const double rpx = std::min(c.p.radius * 0.5 * c.depth.height / (halfHeight(c.cam) * clipW),
                              double(c.p.maxRadiusPx));
  if (!(rpx >= 1.0)) return 1.0;
  const std::array<double, 4> r = noise(nx, ny);
  Vec3 t1 = {v[2], 0.0, -v[0]};
  t1 = scale(t1, 1.0 / length(t1));
  const Vec3 t2 = cross(v, t1);
  double vis = 0.0;
  for (int k = 0; k < c.p.slices; ++k) {
    const double phi = (k + r[0]) * kPi / c.p.slices;
    const Vec3 ortho = add(scale(t1, std::cos(phi)), scale(t2, std::sin(phi)));
    const auto om = screenDirection(c, pos, ortho);
    Vec3 axis = cross(ortho, v);
    axis = scale(axis, 1.0 / length(axis));
    const Vec3 pn = sub(n, scale(axis, dot(n, axis)));
    const double pnLen = length(pn);
    if (!(pnLen > 1e-6)) continue;
    const double cosN = std::clamp(dot(pn, v) / pnLen, -1.0, 1.0);
    const double nang = (dot(ortho, pn) < 0.0 ? -1.0 : 1.0) * std::acos(cosN);
    const double lowPos = std::cos(nang + 0.5 * kPi), lowNeg = std::cos(nang - 0.5 * kPi);
    const double cx = x + 0.5, cy = y + 0.5;
    const double hp = horizon(c, cx, cy, pos, v, om[0], om[1], rpx, r[1], lowPos);
    const double hn = horizon(c, cx, cy, pos, v, -om[0], -om[1], rpx, r[1], lowNeg);
    vis += pnLen * arcPair(nang, cosN, hp, hn);
  }
  return std::clamp(vis / c.p.slices, 0.0, 1.0);
}

inline double depthWeight(double zc, double zi) {
  const double r = (zi - zc) / (0.04 * std::max(zc, 1e-4));
  return std::exp(-r * r);
}

// One axis of the denoise on channel 0, weights from channel 1.
inline ImageD denoise(const ImageD& in, int radius, int dx, int dy) {
  if (radius == 0) return in;
  ImageD out = in;
  const double sigma = 0.5 * (radius + 1);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const double zc = in.at(x, y, 1);
      double sum = in.at(x, y, 0), wsum = 1.0;
      for (int k = 1; k <= radius; ++k) {
        const double g = std::exp(-double(k * k) / (2.0 * sigma * sigma));
        for (int side : {-1, 1}) {
          const int sx = x + side * k * dx, sy = y + side * k * dy;
          const double w = g * depthWeight(zc, in.clamped(sx, sy, 1));
          sum += w * in.clamped(sx, sy, 0), wsum += w;
        }
      }
      out.at(x, y, 0) = sum / wsum;
    }
  return out;
}

// apply.glsl's depth-aware upsample of the half-resolution result `half` (channel 0 visibility,
// 1 linear depth) to full-resolution pixel (x, y): texel p is pixel 2p, odd pixels lie halfway.
inline double upsample(const CameraParams& cam, const ImageD& depth, const ImageD& half, int x,
                       int y) {
  const double d = depth.at(x, y, 0);
  if (!(d < 1.0)) return 1.0;
  const double zc = std::min(linearDepth(cam, d), 65000.0);
  const int p0x = std::min(x / 2, half.width - 1), p0y = std::min(y / 2, half.height - 1);
  const int p1x = std::min(p0x + 1, half.width - 1), p1y = std::min(p0y + 1, half.height - 1);
  const double fx = (x % 2 == 1 && p1x > p0x) ? 0.5 : 0.0;
  const double fy = (y % 2 == 1 && p1y > p0y) ? 0.5 : 0.0;
  double sum = 0.0, wsum = 0.0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const double b = (i == 0 ? 1.0 - fx : fx) * (j == 0 ? 1.0 - fy : fy);
      if (b == 0.0) continue;
      const int tx = i == 0 ? p0x : p1x, ty = j == 0 ? p0y : p1y;
      const double w = b * depthWeight(zc, half.at(tx, ty, 1));
      sum += w * half.at(tx, ty, 0), wsum += w;
    }
  return wsum > 1e-3 ? sum / wsum : half.at(p0x, p0y, 0);
}

}  // namespace ssao_detail

// The raw estimate (the gtao pass) as bounds, with the linear depth in channel 1.
inline SsaoResult ssaoEstimate(const CameraParams& cam, const ImageD& depth, const ImageD& normal,
                               const SsaoParams& p, const SsaoNoise& noise) {
  SsaoResult r;
  r.lo = ImageD(depth.width, depth.height);
  r.hi = r.lo;
  const ssao_detail::Ctx c{cam, depth, normal, p};
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const double a = ssao_detail::pixel(c, noise, x, y, x, y);
      const double z = std::min(linearDepth(cam, depth.at(x, y, 0)), 65000.0);
      r.lo.at(x, y, 0) = r.hi.at(x, y, 0) = a;
      r.lo.at(x, y, 1) = r.hi.at(x, y, 1) = z;
    }
  return r;
}

// resolution half: the estimate of pixel 2p at every texel p of the half-resolution image
// (max(1, floor(size / 2)) in each axis), denoised there, then upsampled; before `strength`.
inline ImageD ssaoHalfVisibility(const CameraParams& cam, const ImageD& depth, const ImageD& normal,
                                 const SsaoParams& p, const SsaoNoise& noise) {
  ImageD half(std::max(1, depth.width / 2), std::max(1, depth.height / 2));
  const ssao_detail::Ctx c{cam, depth, normal, p};
  for (int y = 0; y < half.height; ++y)
    for (int x = 0; x < half.width; ++x) {
      half.at(x, y, 0) = ssao_detail::pixel(c, noise, 2 * x, 2 * y, x, y);
      half.at(x, y, 1) = std::min(linearDepth(cam, depth.at(2 * x, 2 * y, 0)), 65000.0);
    }
  half = ssao_detail::denoise(ssao_detail::denoise(half, p.denoise, 1, 0), p.denoise, 0, 1);
  ImageD full(depth.width, depth.height);
  for (int y = 0; y < full.height; ++y)
    for (int x = 0; x < full.width; ++x)
      full.at(x, y, 0) = ssao_detail::upsample(cam, depth, half, x, y);
  return full;
}

// The visibility after the denoise and `strength` (view = ao), as bounds: the denoise is an
// average with positive weights and the power is monotonic, so bounds map to bounds.
inline SsaoResult ssao(const CameraParams& cam, const ImageD& depth, const ImageD& normal,
                       const SsaoParams& p, const SsaoNoise& noise) {
  SsaoResult r = ssaoEstimate(cam, depth, normal, p, noise);
  for (ImageD* img : {&r.lo, &r.hi}) {
    *img = ssao_detail::denoise(ssao_detail::denoise(*img, p.denoise, 1, 0), p.denoise, 0, 1);
    for (int y = 0; y < img->height; ++y)
      for (int x = 0; x < img->width; ++x) {
        double& a = img->at(x, y, 0);
        a = p.strength == 0.0 ? 1.0 : std::pow(std::clamp(a, 0.0, 1.0), p.strength);
      }
  }
  return r;
}

}  // namespace fx::ref
