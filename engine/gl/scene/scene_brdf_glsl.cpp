// The scene pass's BRDF (docs/shading.md, "A BRDF finite for every configuration"), a GLSL
// string of its own so that tests/scene_gl/test_brdf.cpp compiles the very same functions into a
// compute shader and sweeps them against the double-precision tests/reference/brdf.h.
#include "engine/gl/scene/scene_shaders.h"

namespace fx::gl {
namespace {

const char* kBrdf = R"(
const float PI = 3.14159265358979;

// The material's roughness as GGX's alpha. A perfect mirror has no highlight from a point light,
// so roughness is at least 0.03: alpha 9e-4 bounds the distribution below 4e5.
float fx_alpha(float roughness) {
  float r = clamp(roughness, 0.03, 1.0);
  return r * r;
}

// Trowbridge-Reitz (GGX): alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2), with the bracket written
// as |N x H|^2 + (N.H alpha)^2. The textbook form subtracts two numbers near 1 when N.H is near 1
// and alpha small (a light at the eye over a surface facing it): in fp32 it keeps no correct
// digit there, and an N.H rounded above 1 makes it 0 or negative. |N x H|^2 is 1 - (N.H)^2
// computed without the cancellation, and the sum can't be 0 for unit N and H.
// A half vector below the surface (N.H <= 0, possible only for a viewer behind it) counts as
// N.H = 0, as the textbook form's clamp has it: |N x H|^2 is then 1, which is also its limit as
// N.H falls to 0, so D stays continuous there.
float distributionGgx(vec3 N, vec3 H, float a) {
  vec3 NxH = cross(N, H);
  float NdotH = dot(N, H);
  float s = NdotH > 0.0 ? dot(NxH, NxH) : 1.0;
  NdotH = max(NdotH, 0.0);
  float k = a / max(s + (NdotH * a) * (NdotH * a), 1e-30);
  return k * k / PI;
}

// Smith height-correlated visibility, G / (4 N.L N.V) folded in (Heitz 2014). Both cosines are
// at least 1e-4, so it is finite; at N.L -> 0 the caller's factor N.L takes it to 0.
float visibilitySmithGgx(float NdotV, float NdotL, float a) {
  float a2 = a * a;
  float gv = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float gl = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  return 0.5 / (gv + gl);
}

vec3 fresnelSchlick(vec3 f0, float VdotH) {
  float m = 1.0 - clamp(VdotH, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
}

// Split-sum environment BRDF for a constant environment (Karis, "Physically based shading on
// mobile"): what the ambient term reflects specularly, so metals are not black without IBL.
vec3 environmentBrdf(vec3 f0, float roughness, float NdotV) {
  const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
  const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
  vec4 r = clamp(roughness, 0.0, 1.0) * c0 + c1;
  float a004 = min(r.x * r.x, exp2(-9.28 * clamp(NdotV, 0.0, 1.0))) * r.x + r.y;
  vec2 ab = vec2(-1.04, 1.04) * a004 + r.zw;
  return f0 * ab.x + ab.y;
}

// Reflected radiance per unit of incoming irradiance along L: (diffuse + specular) N.L, for unit
// N, V and L. 0 for a light behind the surface. A viewer behind the surface (a back-facing
// shading normal, from a normal map) counts as grazing, N.V = 1e-4, so the result stays finite
// and continuous as V crosses the surface. When L = -V, L + V has no direction: the half vector
// is then N, where the specular lobe is continuous in the limit.
vec3 fx_brdf(vec3 N, vec3 V, vec3 L, vec3 diffuse, vec3 f0, float a) {
  float NdotL = dot(N, L);
  if (!(NdotL > 0.0)) return vec3(0.0);
  vec3 h = L + V;
  float h2 = dot(h, h);
  vec3 H = h2 > 1e-12 ? h * inversesqrt(h2) : N;
  float NdotV = max(dot(N, V), 1e-4);
  float VdotH = dot(V, H);
  vec3 F = fresnelSchlick(f0, VdotH);
  vec3 specular = F * (distributionGgx(N, H, a) * visibilitySmithGgx(NdotV, max(NdotL, 1e-4), a));
  vec3 lambert = (1.0 - F) * diffuse / PI;
  return (lambert + specular) * NdotL;
}
)";

}  // namespace

const char* sceneBrdfSource() { return kBrdf; }

}  // namespace fx::gl
