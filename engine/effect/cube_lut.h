// Adobe .cube 3D LUTs (Cube LUT Specification 1.0): parsing with file:line:col errors, and the
// double-precision trilinear lookup that the GPU colour-grade test compares against.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace fx::effect {

struct CubeLut {
  std::string title;
  int size = 0;  // N: the lattice is N x N x N
  float domainMin[3] = {0, 0, 0}, domainMax[3] = {1, 1, 1};
  // N^3 RGB triplets in file order: red varies fastest, then green, then blue. The triplet of
  // lattice point (r, g, b) starts at ((b * N + g) * N + r) * 3, which is also the texel order
  // of a GL 3D texture of width, height and depth N uploaded from this array.
  std::vector<float> rgb;

  [[nodiscard]] const float* at(int r, int g, int b) const {
    return &rgb[((size_t(b) * size_t(size) + size_t(g)) * size_t(size) + size_t(r)) * 3];
  }
};

// Accepts TITLE "text", LUT_3D_SIZE N (2..256), DOMAIN_MIN r g b, DOMAIN_MAX r g b and
// LUT_3D_INPUT_RANGE lo hi (older Resolve files; sets both domains), '#' comments, blank lines,
// LF or CRLF line ends, and a UTF-8 byte-order mark. Keywords come before the table. Columns
// count bytes from 1. `file` only names the source in errors.
[[nodiscard]] Result<CubeLut> parseCube(const std::string& text, const std::string& file);

[[nodiscard]] Result<CubeLut> loadCube(const std::string& path);

// Trilinear lookup in double precision. Each input channel is clamped to the domain (NaN counts
// as the domain's minimum), mapped to a lattice coordinate t = (c - min) / (max - min) * (N-1)
// and interpolated between lattice points floor(t) and floor(t)+1, so lattice points are
// returned exactly. This is what a GL 3D texture with GL_LINEAR filtering and CLAMP_TO_EDGE
// gives for the texture coordinate (c - min) / (max - min) * (N-1)/N + 0.5/N: texel centres sit
// at (i + 0.5)/N. (GPUs quantise the filter weights, often to 8 bits: tests must allow for it.)
[[nodiscard]] std::array<double, 3> sampleCube(const CubeLut& lut, double r, double g, double b);

// The lattice cell of a colour, as both GPU lookups find it: each channel clamped to the domain
// (NaN as its minimum), scaled to t in [0, N-1], the cell's first corner floor(t) (at most N-2,
// so a cell always has a second corner) and the fraction t - corner.
struct CubeCell {
  int corner[3];
  double frac[3];
};
[[nodiscard]] CubeCell cubeCell(const CubeLut& lut, double r, double g, double b);

}  // namespace fx::effect
