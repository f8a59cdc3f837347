// A windowed GL 4.5 core context through GLFW, for the viewer. Kept apart from engine/gl so the
// headless CLI and GPU benchmarks never link GLFW or X11.
#pragma once

#include <memory>
#include <string>

#include "engine/core/error.h"
#include "engine/gl/context.h"

struct GLFWwindow;

namespace fx::gl {

struct WindowOptions {
  int width = 1280, height = 720;
  std::string title = "fxgraph";
  bool visible = true;
  bool vsync = true;
  bool debug = true;
};

class WindowContext {
 public:
  [[nodiscard]] static Result<std::unique_ptr<WindowContext>> create(
      const WindowOptions& options = {});
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  [[nodiscard]] GLFWwindow* window() const { return window_; }
  [[nodiscard]] const ContextInfo& info() const { return info_; }
  [[nodiscard]] bool shouldClose() const;
  void swapBuffers();
  void framebufferSize(int* width, int* height) const;

 private:
  WindowContext() = default;
  GLFWwindow* window_ = nullptr;
  ContextInfo info_;
};

}  // namespace fx::gl
