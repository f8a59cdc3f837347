// One headless context per test binary, created on first use. Every GL test really renders on
// whatever EGL gives: Mesa llvmpipe on CI, the GPU on the device machine.
#pragma once

#include <doctest/doctest.h>

#include "engine/gl/context.h"

namespace fx::test {

inline gl::HeadlessContext& glContext() {
  static auto ctx = gl::HeadlessContext::create();
  if (!ctx) FAIL(errorText(ctx));
  return *ctx.value();
}

}  // namespace fx::test
