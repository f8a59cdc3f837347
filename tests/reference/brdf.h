// Double-precision reference of the scene pass's BRDF (engine/gl/scene/scene_brdf_glsl.cpp,
// docs/shading.md): GGX with Smith height-correlated visibility, Schlick's Fresnel and a Lambert
// diffuse weighted by 1 - F, for one light direction. In double the textbook forms are exact
// enough everywhere, so this is written as the papers write it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace fx::ref {

using Vec3d = std::array<double, 3>;

inline double dot3(const Vec3d& a, const Vec3d& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Vec3d normalized(Vec3d v) {
  const double n = std::sqrt(dot3(v, v));
  for (double& c : v) c /= n;
  return v;
}

inline double alphaFromRoughness(double roughness) {
  const double r = std::clamp(roughness, 0.03, 1.0);
  return r * r;
}

// (diffuse + specular) N.L per unit irradiance, per channel of `diffuse` and `f0`, for the
// directions of N, V and L; the rules of the shader for the cases without a direction (N.V
// clamped to 1e-4, the half vector N when L = -V). The directions are normalised here, in
// double: a test passes fp32 roundings of unit vectors, whose lengths differ from 1 by about
// 1e-7, and near the specular peak of a low roughness the textbook bracket
// (N.H)^2 (alpha^2 - 1) + 1 is itself only about 1e-6.
inline Vec3d brdf(Vec3d N, Vec3d V, Vec3d L, const Vec3d& diffuse, const Vec3d& f0, double a) {
  N = normalized(N);
  V = normalized(V);
  L = normalized(L);
  const double NdotL = dot3(N, L);
  if (!(NdotL > 0.0)) return {0.0, 0.0, 0.0};
  const Vec3d h = {L[0] + V[0], L[1] + V[1], L[2] + V[2]};
  const Vec3d H = dot3(h, h) > 1e-12 ? normalized(h) : N;
  const double NdotV = std::max(dot3(N, V), 1e-4), NdotH = std::max(dot3(N, H), 0.0);
  const double nl = std::max(NdotL, 1e-4);
  const double a2 = a * a;
  const double d = NdotH * NdotH * (a2 - 1.0) + 1.0;
  const double D = a2 / (M_PI * d * d);
  const double vis = 0.5 / (nl * std::sqrt(NdotV * NdotV * (1.0 - a2) + a2) +
                            NdotV * std::sqrt(nl * nl * (1.0 - a2) + a2));
  const double m = 1.0 - std::clamp(dot3(V, H), 0.0, 1.0);
  Vec3d out;
  for (size_t c = 0; c < 3; ++c) {
    const double F = f0[c] + (1.0 - f0[c]) * std::pow(m, 5.0);
    out[c] = ((1.0 - F) * diffuse[c] / M_PI + F * D * vis) * NdotL;
  }
  return out;
}

}  // namespace fx::ref
