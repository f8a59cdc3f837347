// The scene pass's BRDF is finite and continuous for every configuration (issue 16): the shader's
// own functions (engine/gl/scene/scene_brdf_glsl.cpp), compiled into a compute shader, are swept
// over view, light and normal directions and roughness on the GPU and compared with the double
// reference tests/reference/brdf.h. The sweep is densest where the old form failed: a light at
// the eye over a surface facing it, where N.H is within fp32 rounding of 1.
#include <doctest/doctest.h>
#include <glad/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "engine/gl/scene/scene_shaders.h"
#include "engine/gl/shader.h"
#include "tests/gl/gl_test_context.h"
#include "tests/reference/brdf.h"

namespace {

using fx::ref::Vec3d;

struct Case {
  float n[4], v[4], l[4], diffuse[4], f0[4];  // .w of `diffuse`: the roughness
};

constexpr const char* kSweep = R"(
layout(local_size_x = 64) in;
struct Case { vec4 n, v, l, diffuse, f0; };
layout(std430, binding = 0) readonly buffer In { Case cases[]; };
layout(std430, binding = 1) writeonly buffer Out { vec4 results[]; };
uniform int count;
void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= count) return;
  Case c = cases[i];
  results[i] = vec4(fx_brdf(c.n.xyz, c.v.xyz, c.l.xyz, c.diffuse.rgb, c.f0.rgb,
                            fx_alpha(c.diffuse.w)), 0.0);
}
)";

Vec3d direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

void put(float* to, const Vec3d& v, float w = 0.0f) {
  for (size_t i = 0; i < 3; ++i) to[i] = float(v[i]);
  to[3] = w;
}

Vec3d asDouble(const float* v) { return {v[0], v[1], v[2]}; }

// Every combination of the sweep's angles, roughness values and two materials (a dielectric and
// a metal). Angles are from the normal; the light is often the view (a headlight) or near it.
std::vector<Case> sweep() {
  std::vector<double> thetas = {0.0, 1e-4, 1e-3, 3e-3,   0.01,   0.03, 0.1, 0.3, 0.7,   1.0,
                                1.3, 1.5,  1.57, 1.5707, 1.5708, 1.6,  2.0, 2.6, 3.1416};
  const double roughness[] = {0.0, 0.01, 0.03, 0.05, 0.1, 0.3, 0.6, 1.0};
  std::vector<Case> cases;
  for (int tilt = 0; tilt < 3; ++tilt) {
    // The normal itself tilted, so that no direction lies on a coordinate axis.
    const Vec3d N = fx::ref::normalized(direction(0.37 * tilt, 0.9 * tilt));
    for (double tv : thetas)
      for (double tl : thetas)
        for (double dphi : {0.0, 1e-3, 0.5, 3.14159})
          for (double r : roughness)
            for (int metal = 0; metal < 2; ++metal) {
              // Directions relative to the tilted normal: rotate the z-based ones onto N.
              const Vec3d t = fx::ref::normalized({N[1] - N[2], N[2] - N[0], N[0] - N[1]});
              const Vec3d b = {N[1] * t[2] - N[2] * t[1], N[2] * t[0] - N[0] * t[2],
                               N[0] * t[1] - N[1] * t[0]};
              auto onN = [&](const Vec3d& d) {
                return fx::ref::normalized({d[0] * t[0] + d[1] * b[0] + d[2] * N[0],
                                            d[0] * t[1] + d[1] * b[1] + d[2] * N[1],
                                            d[0] * t[2] + d[1] * b[2] + d[2] * N[2]});
              };
              Case c;
              put(c.n, N);
              put(c.v, onN(direction(tv, 0.2)));
              put(c.l, onN(direction(tl, 0.2 + dphi)));
              put(c.diffuse, metal ? Vec3d{0, 0, 0} : Vec3d{0.8, 0.5, 0.2}, float(r));
              put(c.f0, metal ? Vec3d{0.95, 0.64, 0.54} : Vec3d{0.04, 0.04, 0.04});
              cases.push_back(c);
            }
  }
  return cases;
}

std::vector<float> runOnGpu(const std::vector<Case>& cases) {
  const std::string source = std::string("#version 450\n") + fx::gl::sceneBrdfSource() + kSweep;
  auto program = fx::gl::buildProgram(fx::gl::ShaderStage{GL_COMPUTE_SHADER, source, "brdf"});
  REQUIRE_MESSAGE(program, fx::formatErrors(program.errors()));
  GLuint buffers[2];
  glCreateBuffers(2, buffers);
  glNamedBufferStorage(buffers[0], GLsizeiptr(cases.size() * sizeof(Case)), cases.data(), 0);
  glNamedBufferStorage(buffers[1], GLsizeiptr(cases.size() * 16), nullptr, GL_MAP_READ_BIT);
  glUseProgram(program.value());
  glProgramUniform1i(program.value(), glGetUniformLocation(program.value(), "count"),
                     int(cases.size()));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers[0]);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers[1]);
  glDispatchCompute(GLuint(cases.size() + 63) / 64, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<float> out(cases.size() * 4);
  glGetNamedBufferSubData(buffers[1], 0, GLsizeiptr(out.size() * sizeof(float)), out.data());
  glUseProgram(0);
  glDeleteBuffers(2, buffers);
  glDeleteProgram(program.value());
  return out;
}

// The reference's range over inputs within fp32 rounding of the case's directions: each of N, V
// and L tilted by 2e-7 rad (a unit vector's rounding is about 1e-7 rad) both ways about two
// axes. Where the BRDF is steep in its inputs (a grazing view and light, where L + V is nearly
// 0 and H has almost no direction) the GPU's answer is right when it lies within this range;
// elsewhere the range is a point and the bound is the plain relative error.
std::array<Vec3d, 2> referenceRange(const Case& c) {
  const Vec3d n = asDouble(c.n), v = asDouble(c.v), l = asDouble(c.l);
  const Vec3d diffuse = asDouble(c.diffuse), f0 = asDouble(c.f0);
  const double a = fx::ref::alphaFromRoughness(c.diffuse[3]);
  Vec3d lo = fx::ref::brdf(n, v, l, diffuse, f0, a), hi = lo;
  auto tilt = [](Vec3d d, int axis, double by) {
    d[size_t(axis)] += by;
    return d;
  };
  for (int which = 0; which < 3; ++which)
    for (int axis = 0; axis < 3; ++axis)
      for (double by : {-2e-7, 2e-7}) {
        const Vec3d r =
            fx::ref::brdf(which == 0 ? tilt(n, axis, by) : n, which == 1 ? tilt(v, axis, by) : v,
                          which == 2 ? tilt(l, axis, by) : l, diffuse, f0, a);
        for (size_t k = 0; k < 3; ++k) lo[k] = std::min(lo[k], r[k]), hi[k] = std::max(hi[k], r[k]);
      }
  return {lo, hi};
}

}  // namespace

TEST_CASE("brdf: finite everywhere and within 1e-3 of the double reference over the sweep") {
  fx::test::glContext();
  const std::vector<Case> cases = sweep();
  const std::vector<float> gpu = runOnGpu(cases);
  size_t nonFinite = 0, off = 0;
  double worst = 0.0, peak = 0.0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::array<Vec3d, 2> range = referenceRange(cases[i]);
    for (size_t k = 0; k < 3; ++k) {
      const double got = gpu[i * 4 + k];
      if (!std::isfinite(got)) {
        ++nonFinite;
        continue;
      }
      const double lo = range[0][k], hi = range[1][k];
      const double outside = got < lo ? lo - got : got > hi ? got - hi : 0.0;
      const double err = outside / (std::abs(lo) + 1e-6);
      peak = std::max(peak, hi);
      if (err > 1e-3 && off++ < 5)
        MESSAGE("case ", i, " channel ", k, ": gpu ", got, ", reference in [", lo, ", ", hi,
                "]; N.V ", fx::ref::dot3(asDouble(cases[i].n), asDouble(cases[i].v)), ", N.L ",
                fx::ref::dot3(asDouble(cases[i].n), asDouble(cases[i].l)), ", V.L ",
                fx::ref::dot3(asDouble(cases[i].v), asDouble(cases[i].l)), ", roughness ",
                cases[i].diffuse[3]);
      worst = std::max(worst, err);
    }
  }
  MESSAGE(cases.size(), " cases, worst relative error ", worst, ", largest value ", peak);
  CHECK(nonFinite == 0);
  CHECK(off == 0);
  // The roughness clamp bounds the distribution (1 / (pi alpha^2) at alpha = 9e-4 is 3.9e5) and
  // the cosine clamps the visibility: the sweep's largest value is far inside fp32's range.
  CHECK(peak < 1e9);
}

TEST_CASE("brdf: continuous across the surface and toward roughness 0") {
  fx::test::glContext();
  // A viewer crossing the surface plane (a back-facing shading normal), and roughness falling
  // to 0: neighbouring inputs give neighbouring outputs, never a jump to Inf or 0.
  std::vector<Case> cases;
  const Vec3d N = {0, 0, 1}, L = fx::ref::normalized({0.3, 0.1, 1.0});
  for (int i = 0; i <= 200; ++i) {
    Case c;
    put(c.n, N);
    put(c.l, L);
    put(c.v, direction(1.5 + 0.14 * i / 200.0, 3.0));  // from 86 degrees to 94
    put(c.diffuse, {0.5, 0.5, 0.5}, 0.4f);
    put(c.f0, {0.04, 0.04, 0.04});
    cases.push_back(c);
  }
  for (int i = 0; i <= 200; ++i) {
    Case c;
    put(c.n, N);
    put(c.l, L);
    put(c.v, L);                                                       // the headlight
    put(c.diffuse, {0.5, 0.5, 0.5}, float(0.06 * (200 - i) / 200.0));  // 0.06 down to 0
    put(c.f0, {0.04, 0.04, 0.04});
    cases.push_back(c);
  }
  const std::vector<float> gpu = runOnGpu(cases);
  for (size_t i = 1; i < cases.size(); ++i) {
    if (i == 201) continue;  // the second series starts
    const double a = gpu[(i - 1) * 4], b = gpu[i * 4];
    REQUIRE(std::isfinite(b));
    // Each step changes the value by at most 10% (the roughness series follows 1/alpha^2 until
    // the clamp at 0.03, then stays flat).
    CHECK(std::abs(b - a) <= 0.1 * std::max(std::abs(a), std::abs(b)) + 1e-6);
  }
}
