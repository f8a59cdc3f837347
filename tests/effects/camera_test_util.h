// Effects that read scene.depth, tested without a scene: a camera given by its parameters
// (tests/reference/camera.h) becomes the frame's camera built-ins, and scene.color and
// scene.depth are imports.
#pragma once

#include <cmath>
#include <string>
#include <utility>

#include "tests/effects/effect_harness.h"
#include "tests/reference/camera.h"

namespace fx::test {

// fp32's unit roundoff, 2^-24: the relative error of one rounded operation on the GPU.
inline const double kFp32Eps = std::ldexp(1.0, -24);

inline ref::Vec3 normalized(const ref::Vec3& v) { return ref::scale(v, 1.0 / ref::length(v)); }

inline ref::Vec3 cross(const ref::Vec3& a, const ref::Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Camera `c` moved to `eye` looking along `forward`, level with the world's +y (forward must
// not be vertical), for a width x height target.
inline ref::CameraParams cameraLooking(ref::CameraParams c, const ref::Vec3& eye,
                                       const ref::Vec3& forward, int width, int height) {
  const ref::Vec3 f = normalized(forward);
  c.eye = eye;
  c.right = normalized(cross(f, {0, 1, 0}));
  c.up = cross(c.right, f);
  c.back = ref::scale(f, -1.0);
  c.aspect = double(width) / height;
  return c;
}

inline void toFloats(const ref::Mat4& m, float* out) {
  for (size_t k = 0; k < 16; ++k) out[k] = float(m[k]);
}

// The frame's camera built-ins for camera `c`, with `prev` as the previous frame's camera.
inline gl::FrameInputs cameraInputs(const ref::CameraParams& c, const ref::CameraParams& prev) {
  gl::FrameInputs in;
  in.nearPlane = float(c.znear);
  in.farPlane = float(ref::farValue(c));
  const ref::Mat4 view = ref::viewMatrix(c), proj = ref::projectionMatrix(c);
  toFloats(view, in.view);
  toFloats(proj, in.proj);
  toFloats(ref::inverseViewMatrix(c), in.invView);
  toFloats(ref::inverseProjectionMatrix(c), in.invProj);
  toFloats(ref::multiply(proj, view), in.viewProj);
  toFloats(ref::multiply(ref::projectionMatrix(prev), ref::viewMatrix(prev)), in.prevViewProj);
  return in;
}

// Renders `frames` frames of `expanded` in `mode` with scene.color and scene.depth (r32f) as
// imports under camera `in` (its time advancing 1/60 s a frame) and reads back `output`.
inline Image renderWithDepth(const effect::ExpandedChain& expanded, const Image& color,
                             const Image& depth, gl::FrameInputs in, effect::PassMode mode,
                             int frames = 1) {
  glContext();
  const effect::ExpandedChain chain = effect::withMode(expanded, mode);
  SceneImports scene;
  scene.depth = &depth;
  gl::Executor ex;
  prepareWithScene(ex, chain, color, scene);
  const double t0 = in.time;
  for (int f = 0; f < frames; ++f) {
    in.time = t0 + f / 60.0;
    ex.runFrame(in);
  }
  auto out = ex.readImage(graph::kOutput);
  REQUIRE(out.ok());
  return std::move(out.value());
}

}  // namespace fx::test
