// Double-precision CPU reference of the kuwahara effect (effects/kuwahara): the classic
// 4-square filter and the generalised / anisotropic sector filters, with the structure tensor
// smoothed by gaussian_blur's reference (the effect borrows that shader). Sums are two-pass
// (mean first, then squared deviations): the textbook-stable variance the GPU's shifted sums
// must agree with. Classic marks pixels whose two least variances are too close for fp32 to
// order as `fragile`.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "tests/reference/blur.h"

namespace fx::ref {

enum class KuwaharaMethod { classic, generalised, anisotropic };

// Every method, and each one's name as the effect's "method" parameter spells it.
inline constexpr KuwaharaMethod kKuwaharaMethods[] = {
    KuwaharaMethod::classic, KuwaharaMethod::generalised, KuwaharaMethod::anisotropic};
inline const char* kuwaharaMethodName(KuwaharaMethod m) {
  return m == KuwaharaMethod::classic       ? "classic"
         : m == KuwaharaMethod::generalised ? "generalised"
                                            : "anisotropic";
}

struct KuwaharaParams {
  KuwaharaMethod method = KuwaharaMethod::anisotropic;
  int radius = 4, sectors = 8;
  double sharpness = 8.0, smoothing = 2.0;
};

struct KuwaharaResult {
  ImageD output;
  std::vector<char> fragile;  // per pixel: fp32 may rightly decide otherwise
  std::vector<double> tol;    // per pixel: the bound on |gpu - ref| of its colour channels
  int fragileCount = 0;
};

namespace kuwahara_detail {

inline constexpr double kKuwaharaPi = 3.14159265358979323846;

inline bool finiteRgb(const ImageD& in, int x, int y) {
  return std::isfinite(in.clamped(x, y, 0)) && std::isfinite(in.clamped(x, y, 1)) &&
         std::isfinite(in.clamped(x, y, 2));
}

// A weighted region: taps (offsets' colours) and weights; mean and total variance, two-pass.
struct Region {
  std::vector<double> w;
  std::vector<std::array<double, 3>> c;
  void add(double weight, const std::array<double, 3>& colour) {
    w.push_back(weight);
    c.push_back(colour);
  }
  std::array<double, 3> mean() const {
    double ws = 0;
    std::array<double, 3> m{0, 0, 0};
    for (size_t i = 0; i < w.size(); ++i) {
      ws += w[i];
      for (int k = 0; k < 3; ++k) m[size_t(k)] += w[i] * c[i][size_t(k)];
    }
    for (double& v : m) v /= ws;
    return m;
  }
  double variance() const {
    const std::array<double, 3> m = mean();
    double ws = 0, v = 0;
    for (size_t i = 0; i < w.size(); ++i) {
      ws += w[i];
      for (int k = 0; k < 3; ++k) v += w[i] * std::pow(c[i][size_t(k)] - m[size_t(k)], 2);
    }
    return v / ws;
  }
};

inline std::array<double, 3> rgb(const ImageD& in, int x, int y) {
  return {in.clamped(x, y, 0), in.clamped(x, y, 1), in.clamped(x, y, 2)};
}

// tensor.glsl: Sobel derivatives of v / (1 + v) (negatives 0; non-finite taps as the centre).
inline ImageD tensor(const ImageD& in) {
  ImageD out(in.width, in.height);
  auto comp = [&](int x, int y, int k, double fallback) {
    const double c = in.clamped(x, y, k);
    if (!std::isfinite(c)) return fallback;
    const double v = std::max(c, 0.0);
    return v / (1.0 + v);
  };
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      double e = 0, f = 0, g = 0;
      for (int k = 0; k < 3; ++k) {
        const double m = comp(x, y, k, 0.0);
        double t[9];
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) t[(dy + 1) * 3 + dx + 1] = comp(x + dx, y + dy, k, m);
        const double fx = 0.25 * ((t[2] - t[0]) + 2.0 * (t[5] - t[3]) + (t[8] - t[6]));
        const double fy = 0.25 * ((t[6] - t[0]) + 2.0 * (t[7] - t[1]) + (t[8] - t[2]));
        e += fx * fx;
        f += fx * fy;
        g += fy * fy;
      }
      out.at(x, y, 0) = e;
      out.at(x, y, 1) = f;
      out.at(x, y, 2) = g;
      out.at(x, y, 3) = 1.0;
    }
  return out;
}

inline std::array<double, 3> classic(const ImageD& in, int x, int y, int r, bool* fragile) {
  double best = 0, second = 1e300;
  std::array<double, 3> result{};
  for (int q = 0; q < 4; ++q) {
    const int sx = (q & 1) == 0 ? -1 : 1, sy = q < 2 ? -1 : 1;
    Region reg;
    for (int j = 0; j <= r; ++j)
      for (int i = 0; i <= r; ++i)
        if (finiteRgb(in, x + sx * i, y + sy * j)) reg.add(1.0, rgb(in, x + sx * i, y + sy * j));
    const double v = reg.variance();
    if (q == 0 || v < best) {
      second = q == 0 ? second : best;
      best = v;
      result = reg.mean();
    } else {
      second = std::min(second, v);
    }
  }
  // fp32 variances of values <= M carry errors of ~(r+1)^2 2^-24 M^2 relative terms; an order
  // decided by less than 1e-4 of the variance (or 1e-9 absolute) may rightly differ.
  *fragile = second - best <= 1e-4 * best + 1e-9;
  return result;
}

// The fp32 bound of a sector filter's result (docs/effects/kuwahara.md, "Tolerance"): the
// shifted sums of n taps of deviations <= dmax cost n 2^-24 dmax each, the shift K adds 2 ulps of
// |K|; log2 and exp2 of the weights (a few ulps of values up to q log2(255 sigma)) and the
// sigma's own error move the weights by up to 1e-5 relative, which moves the result by that
// times the spread of the sector means around it. The orientation comes from an fp32 tensor
// (relative error ~1e-6, more where the gradient is tiny): its angle is off by that / A, which
// shifts the sector weights of every tap by up to N / 4 times that, relative. Where the angle is
// unknown beyond 1e-2 radians the pixel is fragile.
struct SectorResult {
  std::array<double, 3> colour;
  double tol = 0;
  bool fragile = false;
};

inline SectorResult sectors(const ImageD& in, const ImageD& tensor, int x, int y,
                            const KuwaharaParams& p, bool anisotropic) {
  double tx = 1, ty = 0, aniso = 0;
  if (anisotropic) {
    const double e = tensor.at(x, y, 0), f = tensor.at(x, y, 1), g = tensor.at(x, y, 2);
    const double root = std::sqrt((e - g) * (e - g) + 4 * f * f);
    // The major eigenvector, (F, l1 - E) ~ (l1 - G, F) sign(F), as kuwahara.glsl forms it.
    double gx = f, gy = 0.5 * (g - e + root);
    if (e >= g) {
      gx = 0.5 * (e - g + root) * (f < 0 ? -1.0 : 1.0);
      gy = f * (f < 0 ? -1.0 : 1.0);
    }
    const double len = std::hypot(gx, gy);
    if (len > 0 && e + g > 0) {
      tx = gy / len;
      ty = -gx / len;
      aniso = std::clamp(root / (e + g), 0.0, 1.0);
    }
  }
  const double nx = -ty, ny = tx;
  const double a = p.radius * (1 + aniso), b = p.radius / (1 + aniso);
  const int reach = int(std::ceil(a));
  const int n = p.sectors;
  std::vector<Region> reg(static_cast<size_t>(n));
  for (Region& rg : reg) rg.add(1.0, rgb(in, x, y));
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const double vx = (dx * tx + dy * ty) / a, vy = (dx * nx + dy * ny) / b;
      const double rho2 = vx * vx + vy * vy;
      if (rho2 >= 1.0 || !finiteRgb(in, x + dx, y + dy)) continue;
      const double radial = (1 - rho2) * (1 - rho2);
      double pos = std::atan2(vy, vx) * n / (2 * kKuwaharaPi);
      if (pos < 0) pos += n;
      const double lower = std::floor(pos), frac = pos - lower;
      const int s0 = int(lower) % n, s1 = (s0 + 1) % n;
      const double c2 = std::pow(std::cos(kKuwaharaPi / 2 * frac), 2);
      reg[size_t(s0)].add(radial * c2, rgb(in, x + dx, y + dy));
      reg[size_t(s1)].add(radial * (1 - c2), rgb(in, x + dx, y + dy));
    }
  std::vector<double> logw(static_cast<size_t>(n));
  double best = 1e300;
  for (int s = 0; s < n; ++s) {
    const double sigma = std::sqrt(std::max(reg[size_t(s)].variance(), 0.0));
    const double l = p.sharpness * std::log2(std::max(255.0 * sigma, 1e-30));
    logw[size_t(s)] = std::max(l, 0.0) + std::log2(1.0 + std::exp2(-std::abs(l)));
    best = std::min(best, logw[size_t(s)]);
  }
  std::array<double, 3> sum{0, 0, 0};
  double ws = 0;
  for (int s = 0; s < n; ++s) {
    const double w = std::exp2(best - logw[size_t(s)]);
    const std::array<double, 3> m = reg[size_t(s)].mean();
    for (int k = 0; k < 3; ++k) sum[size_t(k)] += w * m[size_t(k)];
    ws += w;
  }
  for (double& v : sum) v /= ws;
  SectorResult res;
  res.colour = sum;
  double spread = 0, dmax = 0;
  const std::array<double, 3> k = rgb(in, x, y);
  for (int s = 0; s < n; ++s) {
    const std::array<double, 3> m = reg[size_t(s)].mean();
    for (int c = 0; c < 3; ++c) spread = std::max(spread, std::abs(m[size_t(c)] - sum[size_t(c)]));
    for (const auto& col : reg[size_t(s)].c)
      for (int c = 0; c < 3; ++c) dmax = std::max(dmax, std::abs(col[size_t(c)] - k[size_t(c)]));
  }
  const double u = std::ldexp(1.0, -24), taps = double((2 * reach + 1) * (2 * reach + 1));
  // The tensor's relative error: 1e-6 from the fp32 sums, plus the compressed taps' rounding
  // (u each) relative to the gradient they make, sqrt(E + G); on bright regions, where
  // v / (1 + v) flattens the noise below fp32's spacing, this is what limits the orientation.
  const double e = anisotropic ? tensor.at(x, y, 0) + tensor.at(x, y, 2) : 0.0;
  const double tensorRel = 1e-6 + 4.0 * u / std::sqrt(std::max(e, 1e-300));
  const double rotation = anisotropic ? tensorRel / std::max(aniso, 1e-3) * n / 4.0 : 0.0;
  res.tol = 4.0 * (taps * u * dmax +
                   2.0 * u * std::max({std::abs(k[0]), std::abs(k[1]), std::abs(k[2])}) +
                   (1e-5 + rotation) * spread);
  res.fragile = anisotropic && tensorRel > 1e-2 * aniso && spread > 0;
  return res;
}

}  // namespace kuwahara_detail

// In GL order (row 0 at the bottom), where the GPU breaks classic's ties.
inline KuwaharaResult kuwaharaGl(const ImageD& in, const KuwaharaParams& p) {
  namespace d = kuwahara_detail;
  KuwaharaResult r;
  r.output = in;
  r.fragile.assign(size_t(in.width) * size_t(in.height), 0);
  r.tol.assign(r.fragile.size(), 0.0);
  const ImageD t =
      p.method == KuwaharaMethod::anisotropic ? gaussianBlur(d::tensor(in), p.smoothing) : ImageD();
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      if (!d::finiteRgb(in, x, y)) continue;
      std::array<double, 3> c;
      const size_t id = size_t(y) * size_t(in.width) + size_t(x);
      bool fragile = false;
      if (p.method == KuwaharaMethod::classic) {
        c = d::classic(in, x, y, p.radius, &fragile);
        // A mean of n = (r + 1)^2 taps shifted by K: n ulps of the largest deviation from K,
        // plus 2 ulps of |K| (bright flat regions stay tight: the deviations are small).
        double dmax = 0, kmax = 0;
        for (int dy = -p.radius; dy <= p.radius; ++dy)
          for (int dx = -p.radius; dx <= p.radius; ++dx)
            if (d::finiteRgb(in, x + dx, y + dy))
              for (int k = 0; k < 3; ++k)
                dmax = std::max(dmax, std::abs(in.clamped(x + dx, y + dy, k) - in.at(x, y, k)));
        for (int k = 0; k < 3; ++k) kmax = std::max(kmax, std::abs(in.at(x, y, k)));
        const double n = double((p.radius + 1) * (p.radius + 1));
        r.tol[id] = 4.0 * std::ldexp(1.0, -24) * (n * dmax + 2.0 * kmax);
      } else {
        const d::SectorResult s =
            d::sectors(in, t, x, y, p, p.method == KuwaharaMethod::anisotropic);
        c = s.colour;
        fragile = s.fragile;
        r.tol[id] = s.tol;
      }
      r.fragile[id] = fragile;
      r.fragileCount += fragile;
      for (int k = 0; k < 3; ++k) r.output.at(x, y, k) = c[size_t(k)];
    }
  return r;
}

// In image order (top row first).
inline KuwaharaResult kuwahara(const ImageD& in, const KuwaharaParams& p) {
  return flipResultY(kuwaharaGl(flipY(in), p));
}

}  // namespace fx::ref
