// Double-precision reference of effects/lens_stars in GL order (row 0 at the bottom, as the
// shaders index the textures): the half-resolution bright pass, Kawase's three streak passes per
// direction with GL's bilinear filter, the quarter-resolution ghosts and halo, and the
// full-resolution sum. Each step mirrors its shader; tests/effects/test_lens_stars.cpp states
// the tolerances.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/reference/blur.h"

namespace fx::ref {

struct LensStarsParams {
  double threshold = 1.5, knee = 0.5, intensity = 0.25;
  int streaks = 4;
  double angle = 45.0, streakLength = 40.0;
  int taps = 4;  // quality: low 3, medium 4, high 5
  int ghosts = 0;
  double ghostDispersal = 0.35, halo = 0.0, haloWidth = 0.45, ghostIntensity = 0.1;
};

namespace lens_detail {

constexpr double kPi = 3.14159265358979323846;

// bloom_sanitize then the soft-knee threshold (effects/lens_stars/bright.glsl).
inline void threshold(const LensStarsParams& p, const double* in, double* out) {
  double c[3];
  for (int k = 0; k < 3; ++k) c[k] = std::isfinite(in[k]) ? std::clamp(in[k], 0.0, 65504.0) : 0.0;
  const double br = std::max(c[0], std::max(c[1], c[2]));
  const double k = p.threshold * p.knee;
  double soft = std::clamp(br - p.threshold + k, 0.0, 2.0 * k);
  soft = soft * soft / (4.0 * k + 1e-5);
  const double f = std::max(soft, br - p.threshold) / std::max(br, 1e-5);
  for (int j = 0; j < 3; ++j) out[j] = c[j] * f;
}

// GL's bilinear filter with clamp to edge at uv, RGB.
inline void bilinear(const ImageD& img, double u, double v, double* out) {
  const double fx = u * img.width - 0.5, fy = v * img.height - 0.5;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const double ax = fx - x0, ay = fy - y0;
  for (int c = 0; c < 3; ++c)
    out[c] = (1 - ay) * ((1 - ax) * img.clamped(x0, y0, c) + ax * img.clamped(x0 + 1, y0, c)) +
             ay * ((1 - ax) * img.clamped(x0, y0 + 1, c) + ax * img.clamped(x0 + 1, y0 + 1, c));
}

inline ImageD bright(const ImageD& in, const LensStarsParams& p) {
  ImageD out(std::max(1, in.width / 2), std::max(1, in.height / 2));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      double sum[3] = {0, 0, 0};
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int sx = std::clamp(2 * x + dx, 0, in.width - 1);
          const int sy = std::clamp(2 * y + dy, 0, in.height - 1);
          double px[3] = {in.at(sx, sy, 0), in.at(sx, sy, 1), in.at(sx, sy, 2)}, t[3];
          threshold(p, px, t);
          for (int c = 0; c < 3; ++c) sum[c] += t[c];
        }
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = std::min(0.25 * sum[c], 65504.0);
    }
  return out;
}

// One streak pass (streak.glsl) of direction k.
inline ImageD streakPass(const ImageD& src, const LensStarsParams& p, int pass, int k) {
  ImageD out(src.width, src.height);
  const int b = p.taps;
  const double spacing = pass == 0 ? 1.0 : pass == 1 ? double(b) : double(b * b);
  const double theta = p.angle * kPi / 180.0 + 2.0 * kPi * k / p.streaks;
  const double sx = std::cos(theta) * spacing / src.width,
               sy = std::sin(theta) * spacing / src.height;
  const double a = std::exp(-2.0 / p.streakLength);
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      const double u = (x + 0.5) / src.width, v = (y + 0.5) / src.height;
      double sum[3] = {0, 0, 0}, wsum = 0;
      for (int s = 0; s < b; ++s) {
        const double w = std::pow(a, spacing * s);
        double t[3];
        bilinear(src, u + s * sx, v + s * sy, t);
        for (int c = 0; c < 3; ++c) sum[c] += w * t[c];
        wsum += w;
      }
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = sum[c] / wsum;
    }
  return out;
}

inline double fade(double px, double py, double power) {
  return std::pow(std::max(1.0 - std::hypot(0.5 - px, 0.5 - py) / 0.70710678, 0.0), power);
}

inline double fract(double v) { return v - std::floor(v); }

// ghost.glsl at quarter resolution.
inline ImageD ghosts(const ImageD& br, const LensStarsParams& p) {
  ImageD out(std::max(1, br.width / 2), std::max(1, br.height / 2));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const double fu = 1.0 - (x + 0.5) / out.width, fv = 1.0 - (y + 0.5) / out.height;
      const double gu = (0.5 - fu) * p.ghostDispersal, gv = (0.5 - fv) * p.ghostDispersal;
      double sum[3] = {0, 0, 0}, t[3];
      for (int i = 0; i < p.ghosts; ++i) {
        const double pu = fract(fu + gu * i), pv = fract(fv + gv * i);
        bilinear(br, pu, pv, t);
        const double f = fade(pu, pv, 10.0);
        for (int c = 0; c < 3; ++c) sum[c] += t[c] * f;
      }
      const double gl = std::hypot(gu, gv);
      if (p.halo > 0.0 && gl > 1e-6) {
        const double pu = fu + gu / gl * p.haloWidth, pv = fv + gv / gl * p.haloWidth;
        bilinear(br, pu, pv, t);
        const double f = fade(fract(pu), fract(pv), 5.0);
        for (int c = 0; c < 3; ++c) sum[c] += p.halo * t[c] * f;
      }
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = sum[c];
    }
  return out;
}

}  // namespace lens_detail

// The streaks summed over the directions, at half resolution (streak2[N-1]).
inline ImageD lensStarsStreaks(const ImageD& in, const LensStarsParams& p) {
  const ImageD br = lens_detail::bright(in, p);
  ImageD acc(br.width, br.height);
  for (int k = 0; k < p.streaks; ++k) {
    ImageD s = br;
    for (int pass = 0; pass < 3; ++pass) s = lens_detail::streakPass(s, p, pass, k);
    for (size_t i = 0; i < acc.rgba.size(); ++i) acc.rgba[i] += s.rgba[i];
  }
  return acc;
}

// The effect's output in GL order; alpha and non-finite input pass through.
inline ImageD lensStars(const ImageD& in, const LensStarsParams& p) {
  const ImageD stars = lensStarsStreaks(in, p);
  const bool flare = p.ghosts > 0 || p.halo > 0.0;
  const ImageD gh = flare ? lens_detail::ghosts(lens_detail::bright(in, p), p) : ImageD(1, 1);
  ImageD out = in;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const double u = (x + 0.5) / in.width, v = (y + 0.5) / in.height;
      double s[3], g[3] = {0, 0, 0};
      lens_detail::bilinear(stars, u, v, s);
      if (flare) lens_detail::bilinear(gh, u, v, g);
      for (int c = 0; c < 3; ++c)
        out.at(x, y, c) = in.at(x, y, c) + p.intensity / p.streaks * s[c] + p.ghostIntensity * g[c];
    }
  return out;
}

}  // namespace fx::ref
