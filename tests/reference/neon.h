// Double-precision CPU reference of the neon effect (effects/neon): the edge strength of edge's
// reference (white lines over no image), times an HSL line colour and the intensity, blurred by
// gaussian_blur's reference into a glow, added over the image scaled by the background.
#pragma once

#include <algorithm>
#include <cmath>

#include "tests/reference/blur.h"
#include "tests/reference/color.h"
#include "tests/reference/edge.h"

namespace fx::ref {

struct NeonParams {
  EdgeParams edge;  // operator, luma, threshold, softness, geometry and its thresholds
  bool imageHue = false;
  double hue = 190.0, hueSpeed = 0.0, hueSpread = 120.0, greySaturation = 0.15;
  double saturation = 1.0, lightness = 0.5, intensity = 3.0;
  double glow = 2.0, glowRadius = 5.0, background = 0.3;
  double time = 0.0;  // fx_time
};

inline bool neonFinite(const ImageD& in, int x, int y) {
  return std::isfinite(in.at(x, y, 0)) && std::isfinite(in.at(x, y, 1)) &&
         std::isfinite(in.at(x, y, 2));
}

// The parameter hue's colour at pixel (x, y) in image order (row 0 at the top): uv is GL's, with
// v up, so the bottom-left corner is (0.5 / w, 0.5 / h).
inline Rgb neonParamColour(const NeonParams& p, int x, int y, int w, int h) {
  const double u = (x + 0.5) / w, v = (h - 1 - y + 0.5) / h;
  const double hue = wrapHue(p.hue + p.hueSpeed * p.time + p.hueSpread * 0.5 * (u + v));
  return hslToRgb({hue, p.saturation, p.lightness});
}

// The image's hue at full saturation and lightness, faded into `fallback` below the grey
// saturation (lines.glsl says why).
inline Rgb neonImageColour(const NeonParams& p, Rgb c, const Rgb& fallback) {
  for (double& v : c) v = std::max(v, 0.0);
  const double hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  const double s = hi > 0.0 ? (hi - lo) / hi : 0.0;
  const double w = std::clamp(s / p.greySaturation, 0.0, 1.0);
  if (w == 0.0) return fallback;
  const Rgb own =
      hslToRgb({rgbToHsl({c[0] / hi, c[1] / hi, c[2] / hi})[0], p.saturation, p.lightness});
  Rgb out;
  for (int k = 0; k < 3; ++k)
    out[size_t(k)] = fallback[size_t(k)] + w * (own[size_t(k)] - fallback[size_t(k)]);
  return out;
}

// The lines pass: e * intensity * colour, 0 at non-finite pixels. `geomDepth` and `geomNormal`
// are read only with p.edge.geometry.
inline ImageD neonLines(const ImageD& in, const NeonParams& p, const ImageD* depth = nullptr,
                        const ImageD* normal = nullptr) {
  EdgeParams ep = p.edge;
  ep.color = {1.0, 1.0, 1.0};
  ep.image = 0.0;
  const ImageD e = edge(in, ep, depth, normal);
  ImageD lines(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      if (!neonFinite(in, x, y)) continue;
      Rgb colour = neonParamColour(p, x, y, in.width, in.height);
      if (p.imageHue)
        colour = neonImageColour(p, {in.at(x, y, 0), in.at(x, y, 1), in.at(x, y, 2)}, colour);
      const double strength = std::clamp(e.at(x, y, 0), 0.0, 1.0);
      for (int k = 0; k < 3; ++k) lines.at(x, y, k) = strength * p.intensity * colour[size_t(k)];
      lines.at(x, y, 3) = 1.0;
    }
  return lines;
}

struct NeonResult {
  ImageD output, lines;
};

inline NeonResult neon(const ImageD& in, const NeonParams& p, const ImageD* depth = nullptr,
                       const ImageD* normal = nullptr) {
  NeonResult r;
  r.lines = neonLines(in, p, depth, normal);
  const ImageD g = gaussianBlur(r.lines, p.glowRadius);
  r.output = in;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      if (!neonFinite(in, x, y)) continue;
      for (int k = 0; k < 3; ++k)
        r.output.at(x, y, k) =
            in.at(x, y, k) * p.background + r.lines.at(x, y, k) + p.glow * g.at(x, y, k);
    }
  return r;
}

}  // namespace fx::ref
