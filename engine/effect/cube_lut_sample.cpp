// loadCube (file reading) and sampleCube (the CPU reference lookup).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "engine/core/error_ids.h"
#include "engine/effect/cube_lut.h"

namespace fx::effect {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

Result<CubeLut> loadCube(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  const SourceLoc loc{path, 0, 0};
  if (!f)
    return makeError(ErrorId::file_unreadable, loc,
                     std::string("cannot open LUT file: ") + std::strerror(errno));
  std::string text;
  char buf[1 << 16];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f.get())) > 0;) {
    text.append(buf, n);
    // A 256^3 table is about 0.5 GB of text; anything far past that is not a LUT.
    if (text.size() > (size_t(1) << 30))
      return makeError(ErrorId::file_too_large, loc, "file is too large for a .cube LUT");
  }
  if (std::ferror(f.get())) return makeError(ErrorId::file_unreadable, loc, "cannot read LUT file");
  return parseCube(text, path);
}

std::array<double, 3> sampleCube(const CubeLut& lut, double r, double g, double b) {
  const int n = lut.size;
  int i0[3];
  double f[3];
  const double in[3] = {r, g, b};
  for (int c = 0; c < 3; ++c) {
    const double lo = lut.domainMin[c], hi = lut.domainMax[c];
    double t = (in[c] - lo) / (hi - lo);
    if (!(t > 0.0)) t = 0.0;  // NaN too
    if (t > 1.0) t = 1.0;
    t *= n - 1;
    i0[c] = std::min(int(std::floor(t)), n - 2);
    f[c] = t - i0[c];
  }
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
