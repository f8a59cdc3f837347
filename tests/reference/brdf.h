// Double-precision reference of the scene pass's BRDF (engine/gl/scene/scene_brdf_glsl.cpp,
// docs/shading.md): GGX with Smith height-correlated visibility, Schlick's Fresnel and a Lambert
// diffuse weighted by 1 - F, for one light direction, in double.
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
// directions N, V and L; the rules of the shader for the cases without a direction (N.V clamped
// to 1e-4, the half vector N when L = -V, a half vector below the surface counted as N.H = 0).
// The vectors are used as given: a test passes fp32 roundings of unit vectors, whose lengths
// differ from 1 by about 1e-7, exactly as the shader gets them. D's bracket is therefore written
// |N x H|^2 + (N.H)^2 alpha^2, which for unit vectors is the specification's
// (N.H)^2 (alpha^2 - 1) + 1 but, unlike it, does not assume a length of exactly 1: near the
// specular peak of a low roughness the bracket is about 1e-6, and the specification's form
// would turn a length error of 1e-7 into an error of 10 % there, in double as in fp32.
inline Vec3d brdf(const Vec3d& N, const Vec3d& V, const Vec3d& L, const Vec3d& diffuse,
                  const Vec3d& f0, double a) {
  const double NdotL = dot3(N, L);
  if (!(NdotL > 0.0)) return {0.0, 0.0, 0.0};
  const Vec3d h = {L[0] + V[0], L[1] + V[1], L[2] + V[2]};
  const Vec3d H = dot3(h, h) > 1e-12 ? normalized(h) : N;
  const double NdotV = std::max(dot3(N, V), 1e-4), NdotH = dot3(N, H);
  const double nl = std::max(NdotL, 1e-4);
  const Vec3d NxH = {N[1] * H[2] - N[2] * H[1], N[2] * H[0] - N[0] * H[2],
                     N[0] * H[1] - N[1] * H[0]};
  const double s = NdotH > 0.0 ? dot3(NxH, NxH) : 1.0, c = std::max(NdotH, 0.0) * a;
  const double D = a * a / (M_PI * (s + c * c) * (s + c * c));
  const double a2 = a * a;
  const double vis = 0.5 / (nl * std::sqrt(NdotV * NdotV * (1.0 - a2) + a2) +
                            NdotV * std::sqrt(nl * nl * (1.0 - a2) + a2));
  const double m = 1.0 - std::clamp(dot3(V, H), 0.0, 1.0);
  Vec3d out;
  for (size_t k = 0; k < 3; ++k) {
    const double F = f0[k] + (1.0 - f0[k]) * std::pow(m, 5.0);
    out[k] = ((1.0 - F) * diffuse[k] / M_PI + F * D * vis) * NdotL;
  }
  return out;
}

}  // namespace fx::ref
