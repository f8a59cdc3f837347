// OpenGL 4.5 core contexts: headless through EGL (CLI, tests, GPU benchmarks) and, in
// engine/gl/window/, windowed through GLFW (the viewer). Both load GL through glad.
#pragma once

#include <memory>
#include <string>

#include "engine/core/error.h"

namespace fx::gl {

struct ContextInfo {
  std::string vendor, renderer, version;
  std::string platform;  // "egl-device", "egl-surfaceless", "egl-default" or "glfw"
  int major = 0, minor = 0;
  bool debugOutput = false;  // KHR_debug messages reach fx::log
};

struct HeadlessOptions {
  // "auto" tries the EGL device platform, then Mesa's surfaceless platform, then the default
  // display. FXGRAPH_EGL_PLATFORM=device|surfaceless|default overrides it.
  std::string platform = "auto";
  bool debug = true;  // request a debug context and route KHR_debug output to fx::log
};

// A current GL context with no window, no surface and no X server. Destroying it releases the
// context and the display.
class HeadlessContext {
 public:
  [[nodiscard]] static Result<std::unique_ptr<HeadlessContext>> create(
      const HeadlessOptions& options = {});
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  [[nodiscard]] const ContextInfo& info() const { return info_; }
  [[nodiscard]] bool makeCurrent();

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  ContextInfo info_;
};

// Reads the GL strings of the current context and checks it is at least GL 4.5.
[[nodiscard]] Result<ContextInfo> queryCurrentContext(std::string platform);

// Routes KHR_debug messages of the current context to fx::log (errors as LogLevel::error).
// Returns false where the context has no debug output.
bool installDebugOutput();

}  // namespace fx::gl
