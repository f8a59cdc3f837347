// loadCube (file reading) and sampleCube (the CPU reference lookup).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "engine/core/error_ids.h"
#include "engine/core/file_read.h"
#include "engine/core/limits.h"
#include "engine/effect/cube_lut.h"

namespace fx::effect {

Result<CubeLut> loadCube(const std::string& path) {
  Result<std::string> text = readRegularFile(path, limits::kLutFileBytes, "LUT file");
  if (!text) return text.errors();
  return parseCube(text.value(), path);
}

CubeCell cubeCell(const CubeLut& lut, double r, double g, double b) {
  CubeCell cell{};
  const double in[3] = {r, g, b};
  for (int c = 0; c < 3; ++c) {
    const double lo = lut.domainMin[c], hi = lut.domainMax[c];
    double t = (in[c] - lo) / (hi - lo);
    if (!(t > 0.0)) t = 0.0;  // NaN too
    if (t > 1.0) t = 1.0;
    t *= lut.size - 1;
    cell.corner[c] = std::min(int(std::floor(t)), lut.size - 2);
    cell.frac[c] = t - cell.corner[c];
  }
  return cell;
}

std::array<double, 3> sampleCube(const CubeLut& lut, double r, double g, double b) {
  const CubeCell cell = cubeCell(lut, r, g, b);
  const int* i0 = cell.corner;
  const double* f = cell.frac;
  std::array<double, 3> out = {0, 0, 0};
  for (int corner = 0; corner < 8; ++corner) {
    const int dr = corner & 1, dg = (corner >> 1) & 1, db = (corner >> 2) & 1;
    const double w = (dr ? f[0] : 1 - f[0]) * (dg ? f[1] : 1 - f[1]) * (db ? f[2] : 1 - f[2]);
    if (w == 0.0) continue;  // exact at lattice points, and no 0 * huge surprises
    const float* v = lut.at(i0[0] + dr, i0[1] + dg, i0[2] + db);
    for (int c = 0; c < 3; ++c) out[size_t(c)] += w * double(v[c]);
  }
  return out;
}

}  // namespace fx::effect
