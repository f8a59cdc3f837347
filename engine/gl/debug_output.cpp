// KHR_debug -> fx::log. Notifications are dropped: drivers emit one per buffer allocation.
// Also: reading the current context's strings and version.
#include <glad/gl.h>

#include <string>

#include "engine/core/error_ids.h"
#include "engine/core/log.h"
#include "engine/gl/context.h"

namespace fx::gl {
namespace {

const char* sourceName(GLenum source) {
  switch (source) {
    case GL_DEBUG_SOURCE_API: return "api";
    case GL_DEBUG_SOURCE_SHADER_COMPILER: return "shader compiler";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM: return "window system";
    case GL_DEBUG_SOURCE_THIRD_PARTY: return "third party";
    case GL_DEBUG_SOURCE_APPLICATION: return "application";
    default: return "other";
  }
}

// glad2 declares the callback with GLAD_API_PTR, not APIENTRY (docs/gl-notes.md, "Toolchain").
void GLAD_API_PTR onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                                 GLsizei length, const GLchar* message, const void*) {
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
  LogLevel level = LogLevel::debug;
  // Compile errors come back as error values with the info log; logging them too is noise.
  if (source == GL_DEBUG_SOURCE_SHADER_COMPILER)
    level = LogLevel::debug;
  else if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH)
    level = LogLevel::error;
  else if (severity == GL_DEBUG_SEVERITY_MEDIUM)
    level = LogLevel::warning;
  std::string text = std::string("GL ") + sourceName(source) + " #" + std::to_string(id) + ": ";
  text.append(message, length >= 0 ? size_t(length) : std::char_traits<char>::length(message));
  log(level, text);
}

}  // namespace

bool installDebugOutput() {
  if (!GLAD_GL_KHR_debug && !GLAD_GL_VERSION_4_3) return false;
  GLint flags = 0;
  glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
  glEnable(GL_DEBUG_OUTPUT);
  // Synchronous so a message is logged at the call that caused it.
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onDebugMessage, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr,
                        GL_FALSE);
  return true;
}

Result<ContextInfo> queryCurrentContext(std::string platform) {
  ContextInfo info;
  info.platform = std::move(platform);
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  info.vendor = str(GL_VENDOR);
  info.renderer = str(GL_RENDERER);
  info.version = str(GL_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &info.major);
  glGetIntegerv(GL_MINOR_VERSION, &info.minor);
  if (info.major * 10 + info.minor < 45)
    return makeError(ErrorId::gl_context_unavailable, {},
                     "OpenGL 4.5 core is required, the context gives " + info.version + " (" +
                         info.renderer + ")");
  return info;
}

}  // namespace fx::gl
