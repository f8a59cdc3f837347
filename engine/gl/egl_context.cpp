// Headless GL through EGL. glad dlopens libEGL.so.1 and loads GL through eglGetProcAddress, so
// the binary links neither libEGL nor libGL and runs on Mesa (llvmpipe) and NVIDIA alike.
#include <glad/egl.h>
#include <glad/gl.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/core/error_ids.h"
#include "engine/core/log.h"
#include "engine/gl/context.h"

namespace fx::gl {
namespace {

bool hasExtension(const std::string& list, const char* name) {
  const size_t n = std::strlen(name);
  for (size_t pos = list.find(name); pos != std::string::npos; pos = list.find(name, pos + 1)) {
    const bool startOk = pos == 0 || list[pos - 1] == ' ';
    const bool endOk = pos + n == list.size() || list[pos + n] == ' ';
    if (startOk && endOk) return true;
  }
  return false;
}

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(e);
  }
}

// A display candidate: how to open it and what to call it in ContextInfo::platform.
struct Candidate {
  std::string platform;
  EGLDisplay display = EGL_NO_DISPLAY;
};

// The EXT entry points are looked up directly: glad's first load (before eglInitialize) knows
// only the client extensions, and its second load resets those flags (docs/gl-notes.md,
// "Headless EGL").
std::vector<Candidate> openDisplays(const std::string& clientExts, const std::string& want) {
  std::vector<Candidate> out;
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  const bool platformBase = getPlatformDisplay && hasExtension(clientExts, "EGL_EXT_platform_base");

  // NVIDIA advertises EGL_EXT_device_base but not EGL_EXT_device_enumeration: accept either.
  const bool deviceExts = hasExtension(clientExts, "EGL_EXT_device_enumeration") ||
                          hasExtension(clientExts, "EGL_EXT_device_base");
  if ((want == "auto" || want == "device") && platformBase && deviceExts &&
      hasExtension(clientExts, "EGL_EXT_platform_device")) {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (queryDevices && queryDevices(16, devices, &count)) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY) out.push_back({"egl-device", d});
      }
    }
  }
  if ((want == "auto" || want == "surfaceless") && platformBase &&
      hasExtension(clientExts, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) out.push_back({"egl-surfaceless", d});
  }
  if (want == "auto" || want == "default") {
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d != EGL_NO_DISPLAY) out.push_back({"egl-default", d});
  }
  return out;
}

// Creates a GL 4.5 core context on an initialised display and makes it current with no surface.
EGLContext createContext(EGLDisplay display, bool debug, std::string* why) {
  if (!eglBindAPI(EGL_OPENGL_API)) {
    *why = "eglBindAPI(EGL_OPENGL_API): " + eglErrorName(eglGetError());
    return EGL_NO_CONTEXT;
  }
  const std::string displayExts = eglQueryString(display, EGL_EXTENSIONS);
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(displayExts, "EGL_KHR_no_config_context")) {
    const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                            EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(display, attrs, &config, 1, &n) || n < 1) {
      *why = "no EGL config renders OpenGL";
      return EGL_NO_CONTEXT;
    }
  }
  const EGLint ctxAttrs[] = {EGL_CONTEXT_MAJOR_VERSION,
                             4,
                             EGL_CONTEXT_MINOR_VERSION,
                             5,
                             EGL_CONTEXT_OPENGL_PROFILE_MASK,
                             EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                             EGL_CONTEXT_OPENGL_DEBUG,
                             debug ? EGL_TRUE : EGL_FALSE,
                             EGL_NONE};
  EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, ctxAttrs);
  if (ctx == EGL_NO_CONTEXT) {
    *why = "eglCreateContext(GL 4.5 core): " + eglErrorName(eglGetError());
    return EGL_NO_CONTEXT;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    *why = "surfaceless eglMakeCurrent: " + eglErrorName(eglGetError());
    eglDestroyContext(display, ctx);
    return EGL_NO_CONTEXT;
  }
  return ctx;
}

GLADapiproc loadGL(const char* name) {
  return reinterpret_cast<GLADapiproc>(eglGetProcAddress(name));
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(const HeadlessOptions& options) {
  std::string want = options.platform;
  if (const char* env = std::getenv("FXGRAPH_EGL_PLATFORM")) want = env;
  if (want != "auto" && want != "device" && want != "surfaceless" && want != "default")
    return makeError(ErrorId::gl_context_unavailable, {},
                     "unknown EGL platform '" + want + "' (auto, device, surfaceless, default)");

  if (!gladLoaderLoadEGL(EGL_NO_DISPLAY))
    return makeError(ErrorId::gl_context_unavailable, {},
                     "cannot load libEGL.so.1 (install libegl1 and a driver: Mesa or NVIDIA)");
  const char* exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::string clientExts = exts ? exts : "";  // kept: glad's reload resets its flags

  std::string failures;
  for (const Candidate& c : openDisplays(clientExts, want)) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(c.display, &major, &minor)) {
      failures += "\n  " + c.platform + ": eglInitialize: " + eglErrorName(eglGetError());
      continue;
    }
    gladLoaderLoadEGL(c.display);  // now the display's EGL version and extensions
    std::string why;
    EGLContext ctx = createContext(c.display, options.debug, &why);
    if (ctx == EGL_NO_CONTEXT) {
      failures += "\n  " + c.platform + ": " + why;
      eglTerminate(c.display);
      continue;
    }
    auto info = gladLoadGL(loadGL) ? queryCurrentContext(c.platform)
                                   : Result<ContextInfo>(makeError(ErrorId::gl_context_unavailable,
                                                                   {}, "glad could not load GL"));
    if (!info) {
      failures += "\n  " + c.platform + ": " + info.error().message;
      eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(c.display, ctx);
      eglTerminate(c.display);
      continue;
    }
    std::unique_ptr<HeadlessContext> result(new HeadlessContext());
    result->display_ = c.display;
    result->context_ = ctx;
    result->info_ = std::move(info.value());
    if (options.debug) result->info_.debugOutput = installDebugOutput();
    log(LogLevel::info, "GL " + result->info_.version + " on " + result->info_.renderer + " (" +
                            result->info_.platform + ")");
    return result;
  }
  if (failures.empty()) failures = "\n  no EGL display could be opened (platform: " + want + ")";
  return makeError(ErrorId::gl_context_unavailable, {},
                   "no headless OpenGL 4.5 context:" + failures);
}

HeadlessContext::~HeadlessContext() {
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
}

bool HeadlessContext::makeCurrent() {
  return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

}  // namespace fx::gl
