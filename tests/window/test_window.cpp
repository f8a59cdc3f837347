// The windowed context, for real: a GLFW window on an X server (Xvfb in CI), cleared and read
// back from its default framebuffer.
#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <doctest/doctest.h>

#include "engine/gl/window/window_context.h"

TEST_CASE("GLFW opens a GL 4.5 core window and its framebuffer holds what was drawn") {
  fx::gl::WindowOptions options;
  options.width = 160;
  options.height = 90;
  options.vsync = false;
  auto ctx = fx::gl::WindowContext::create(options);
  REQUIRE_MESSAGE(ctx.ok(), fx::errorText(ctx));
  const fx::gl::ContextInfo& info = ctx.value()->info();
  MESSAGE("window GL_RENDERER = " << info.renderer << ", GL_VERSION = " << info.version);
  CHECK(info.major * 10 + info.minor >= 45);
  CHECK(info.debugOutput);

  int w = 0, h = 0;
  ctx.value()->framebufferSize(&w, &h);
  REQUIRE(w == 160);
  REQUIRE(h == 90);
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  unsigned char px[4] = {};
  glReadBuffer(GL_BACK);
  glReadPixels(w / 2, h / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  CHECK(int(px[0]) == doctest::Approx(64).epsilon(0.02));
  CHECK(int(px[1]) == doctest::Approx(128).epsilon(0.01));
  CHECK(int(px[2]) == doctest::Approx(191).epsilon(0.01));
  ctx.value()->swapBuffers();
  glfwPollEvents();
  CHECK_FALSE(ctx.value()->shouldClose());
}
