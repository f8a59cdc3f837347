#include "app/viewer.h"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <ctime>

#include "app/buffer_view.h"
#include "app/gpu_blit.h"
#include "app/panels.h"
#include "app/viewer_apply.h"
#include "engine/effect/library.h"
#include "engine/gl/window/window_context.h"

namespace fx::viewer {
namespace {

using Clock = std::chrono::steady_clock;

void recordTimings(ViewerState& s, double cpuMs) {
  gl::Executor& ex = s.renderer.executor();
  const std::vector<double>& ms = ex.timers().latestMs();
  double total = 0.0;
  for (size_t k = 0; k < ms.size() && k < ex.passes().size(); ++k) {
    if (ms[k] < 0) continue;
    s.timing.addPass(ex.passes()[k].name, ms[k]);
    total += ms[k];
  }
  s.timing.addFrame(total, cpuMs);
}

std::string screenshotName() {
  char name[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(name, sizeof name, "fxgraph-%Y%m%d-%H%M%S.png", std::localtime(&now));
  return name;
}

void handleKeys(ViewerState& s, GLFWwindow* window) {
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) s.screenshotRequest = screenshotName();
  if (ImGui::IsKeyPressed(GLFW_KEY_F5, false)) s.reloadRequested = true;
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) s.saveRequested = true;
  if (io.WantCaptureKeyboard) return;  // typing in a field: no single-key shortcuts
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) s.playing = !s.playing;
  if (ImGui::IsKeyPressed(GLFW_KEY_TAB, false)) s.showUi = !s.showUi;
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// Reloads and re-applies what changed since the last frame: requests, files on disk, edits.
// Everything goes through the HotReloader, so a broken state never replaces a good one.
void update(ViewerState& s, ViewerReload& target, gl::HotReloader& hr, int& applied) {
  const auto now = [&](ViewerReload::Next next, const char* what) {
    const Clock::time_point start = Clock::now();
    target.next(next);
    const gl::HotReloadResult r = hr.reloadNow();
    reported(s, target, r, msSince(start), what);
    applied = s.model.revision();
  };
  if (s.reloadRequested) {
    s.reloadRequested = false;
    now(ViewerReload::Next::disk, "reloaded from disk");
  }
  if (s.sceneReloadRequested) {
    s.sceneReloadRequested = false;
    now(ViewerReload::Next::scene, "camera");
  }
  const Clock::time_point start = Clock::now();
  const gl::HotReloadResult r = hr.update();  // files saved on disk (debounced)
  reported(s, target, r, msSince(start), "");
  if (r.reloaded) applied = s.model.revision();
  if (s.model.revision() != applied) now(ViewerReload::Next::edit, "edit");
  if (s.saveRequested) {
    s.saveRequested = false;
    saveModel(s);  // the watcher sees the save: it reloads the same chain, uniforms only
  }
}

// The inspected resource as a displayable texture (0 when it cannot be shown), its size, and
// what its colours mean.
struct Inspected {
  uint32_t texture = 0;
  int width = 0, height = 0;
  std::string caption;
};

Inspected inspect(ViewerState& s, GpuBlit& blit, BufferView& buffers) {
  Inspected out;
  const graph::Plan& plan = s.renderer.plan();
  const int r = plan.findResource(s.inspect);
  if (r < 0) return out;
  const graph::PlanResource& res = plan.resources[size_t(r)];
  const bool depth =
      res.format == graph::Format::depth32f || res.format == graph::Format::depth24_stencil8;
  out.width = res.width > 0 ? res.width : plan.width;
  out.height = res.height > 0 ? res.height : plan.height;
  const uint32_t texture = s.renderer.executor().texture(s.inspect);
  const BufferKind kind = bufferKind(res.name, depth);
  const gl::FrameInputs& camera = s.renderer.lastFrame();
  out.texture = kind == BufferKind::color
                    ? blit.toDisplay(texture, out.width, out.height)
                    : buffers.toDisplay(texture, out.width, out.height, kind, camera);
  out.caption = buffers.error().empty() ? bufferCaption(kind, camera) : buffers.error();
  return out;
}

void drawUi(ViewerState& s, GpuBlit& blit, BufferView& buffers) {
  drawChainPanel(s);
  drawParamsPanel(s);
  drawPlanPanel(s);
  drawTimingPanel(s);
  drawTimePanel(s);
  drawErrorPanel(s);
  if (!s.inspect.empty()) {
    const Inspected shown = inspect(s, blit, buffers);
    drawTextureView(s, shown.texture, shown.width, shown.height, shown.caption);
  }
}

}  // namespace

int runViewer(const ViewerArgs& args) {
  gl::WindowOptions options;
  options.width = args.width;
  options.height = args.height;
  options.title = "fxgraph viewer - " + args.chain;
  options.vsync = args.frames == 0;  // --frames runs as fast as it can
  options.debug = false;
  auto window = gl::WindowContext::create(options);
  if (!window) {
    for (const Error& e : window.errors()) std::fprintf(stderr, "%s\n", e.str().c_str());
    return 1;
  }
  GLFWwindow* glfw = window.value()->window();

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is the code's, not a file in the cwd
  applyStyle();
  ImGui_ImplGlfw_InitForOpenGL(glfw, true);
  ImGui_ImplOpenGL3_Init("#version 450");

  int exitCode = 0;
  {
    ViewerState s(effect::defaultEffectPath());
    s.chainPath = args.chain;
    s.showUi = args.showUi;
    s.inspect = args.inspect;
    s.settings.scene = args.scene;
    s.settings.render.width = args.width;
    s.settings.render.height = args.height;
    s.settings.render.expand.fuse = args.fuse;
    ViewerReload target(s);
    gl::HotReloader hr(target);
    s.reloader = &hr;
    const Clock::time_point loadStart = Clock::now();
    const Status loaded = hr.load();
    if (!loaded) {
      // Nothing good to run yet. A scripted run stops; a person gets the window with the
      // errors panel, and the fix loads by itself (the files stay watched).
      std::fprintf(stderr, "%s\n", formatErrors(loaded.errors()).c_str());
      if (args.frames > 0) exitCode = 1;
    }
    gl::HotReloadResult first;
    first.reloaded = true;
    first.ok = loaded.ok();
    reported(s, target, first, msSince(loadStart), "loaded");
    GpuBlit blit;
    BufferView buffers;
    int applied = s.model.revision();
    Clock::time_point last = Clock::now();
    for (int frame = 0; exitCode == 0 && !window.value()->shouldClose(); ++frame) {
      glfwPollEvents();
      const Clock::time_point now = Clock::now();
      const double dt =
          args.frames > 0 ? 1.0 / 60.0 : std::chrono::duration<double>(now - last).count();
      last = now;
      if (s.playing) s.time += dt * s.speed;
      update(s, target, hr, applied);

      int fbw = 0, fbh = 0;
      window.value()->framebufferSize(&fbw, &fbh);
      if (hr.running()) {
        const Clock::time_point cpu0 = Clock::now();
        s.renderer.renderFrame(s.time, dt);
        recordTimings(s, std::chrono::duration<double, std::milli>(Clock::now() - cpu0).count());
        blit.toScreen(s.renderer.executor().texture("output"), s.renderer.width(),
                      s.renderer.height(), fbw, fbh);
      } else {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
      }
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      handleKeys(s, glfw);
      handleCameraMouse(s);
      if (s.showUi) drawUi(s, blit, buffers);
      ImGui::Render();
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, fbw, fbh);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      const bool last_frame = args.frames > 0 && frame + 1 >= args.frames;
      if (last_frame && !args.screenshot.empty()) s.screenshotRequest = args.screenshot;
      if (!s.screenshotRequest.empty()) {
        if (Status st = saveScreenshot(s.screenshotRequest, fbw, fbh); !st) {
          s.errors.push_back(st.errors().front().str());
          if (last_frame) exitCode = 1;
        } else {
          s.status = "screenshot " + s.screenshotRequest;
        }
        s.screenshotRequest.clear();
      }
      window.value()->swapBuffers();
      if (last_frame) break;
    }
    if (exitCode == 0 && (!s.errors.empty() || !hr.errors().empty()) && args.frames > 0) {
      for (const Error& e : hr.errors()) std::fprintf(stderr, "%s\n", e.str().c_str());
      for (const std::string& e : s.errors) std::fprintf(stderr, "%s\n", e.c_str());
      exitCode = 1;  // a scripted run with errors fails, so the test sees them
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return exitCode;
}

}  // namespace fx::viewer
