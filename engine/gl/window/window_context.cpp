#include "engine/gl/window/window_context.h"
#include "engine/core/error_ids.h"

#include <glad/gl.h>
// GLFW after glad, and without its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "engine/core/log.h"

namespace fx::gl {
namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

}  // namespace

Result<std::unique_ptr<WindowContext>> WindowContext::create(const WindowOptions& options) {
  if (!glfwInit())
    return makeError(ErrorId::gl_context_unavailable, {}, "glfwInit failed: " + lastGlfwError());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* window =
      glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (!window) {
    std::string why = lastGlfwError();
    glfwTerminate();
    return makeError(ErrorId::gl_context_unavailable, {},
                     "cannot open a GL 4.5 core window: " + why);
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(options.vsync ? 1 : 0);
  auto info = gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))
                  ? queryCurrentContext("glfw")
                  : Result<ContextInfo>(makeError(ErrorId::gl_context_unavailable, {},
                                                  "glad could not load GL through GLFW"));
  if (!info) {
    glfwDestroyWindow(window);
    glfwTerminate();
    return info.errors();
  }
  std::unique_ptr<WindowContext> ctx(new WindowContext());
  ctx->window_ = window;
  ctx->info_ = std::move(info.value());
  if (options.debug) ctx->info_.debugOutput = installDebugOutput();
  log(LogLevel::info, "GL " + ctx->info_.version + " on " + ctx->info_.renderer + " (window)");
  return ctx;
}

WindowContext::~WindowContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool WindowContext::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }
void WindowContext::swapBuffers() { glfwSwapBuffers(window_); }
void WindowContext::framebufferSize(int* width, int* height) const {
  glfwGetFramebufferSize(window_, width, height);
}

}  // namespace fx::gl
