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

#include "app/file_poll.h"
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

// Reloads and re-applies what changed since the last frame: edits, files on disk, requests.
void update(ViewerState& s, FilePoll& poll, int& applied, Clock::time_point& nextPoll) {
  bool rewatch = false;
  if (s.reloadRequested) {
    s.reloadRequested = false;
    if (loadFromDisk(s)) s.status = "reloaded";
    applied = s.model.revision();
    rewatch = true;
  }
  if (Clock::now() >= nextPoll) {
    nextPoll = Clock::now() + std::chrono::milliseconds(250);
    const std::vector<std::string> changed = poll.changed();
    if (!changed.empty()) {
      s.model.library().clear();  // effect files re-read: declarations may have changed
      bool chainFile = false;
      for (const std::string& f : changed) chainFile = chainFile || f == s.chainPath;
      if (chainFile && !s.model.load(s.chainPath))
        s.errors.push_back("cannot re-read " + s.chainPath);
      if (applyModel(s)) s.status += ", live reload of " + changed.front();
      applied = s.model.revision();
      rewatch = true;
    }
  }
  if (s.model.revision() != applied) {
    applyModel(s);
    applied = s.model.revision();
    rewatch = true;
  }
  if (s.saveRequested) {
    s.saveRequested = false;
    saveModel(s);
    rewatch = true;  // our own save is not an outside change
  }
  if (rewatch) poll.watch(watchedFiles(s));
}

void drawUi(ViewerState& s, GpuBlit& blit) {
  drawChainPanel(s);
  drawParamsPanel(s);
  drawPlanPanel(s);
  drawTimingPanel(s);
  drawTimePanel(s);
  drawErrorPanel(s);
  if (!s.inspect.empty()) {
    const graph::Plan& plan = s.renderer.plan();
    const int r = plan.findResource(s.inspect);
    uint32_t tex = 0;
    int w = 0, h = 0;
    if (r >= 0) {
      const graph::PlanResource& res = plan.resources[size_t(r)];
      const bool depth =
          res.format == graph::Format::depth32f || res.format == graph::Format::depth24_stencil8;
      w = res.width > 0 ? res.width : plan.width;
      h = res.height > 0 ? res.height : plan.height;
      tex = blit.toDisplay(s.renderer.executor().texture(s.inspect), w, h, depth);
    }
    drawTextureView(s, tex, w, h);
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
    s.inspect = args.inspect;
    s.settings.scene = args.scene;
    s.settings.render.width = args.width;
    s.settings.render.height = args.height;
    if (!loadFromDisk(s)) {
      for (const std::string& e : s.errors) std::fprintf(stderr, "%s\n", e.c_str());
      exitCode = 1;
    }
    GpuBlit blit;
    FilePoll poll;
    poll.watch(watchedFiles(s));
    int applied = s.model.revision();
    Clock::time_point nextPoll = Clock::now();
    Clock::time_point last = Clock::now();
    for (int frame = 0; exitCode == 0 && !window.value()->shouldClose(); ++frame) {
      glfwPollEvents();
      const Clock::time_point now = Clock::now();
      const double dt =
          args.frames > 0 ? 1.0 / 60.0 : std::chrono::duration<double>(now - last).count();
      last = now;
      if (s.playing) s.time += dt * s.speed;
      update(s, poll, applied, nextPoll);

      const Clock::time_point cpu0 = Clock::now();
      s.renderer.renderFrame(s.time, dt);
      recordTimings(s, std::chrono::duration<double, std::milli>(Clock::now() - cpu0).count());

      int fbw = 0, fbh = 0;
      window.value()->framebufferSize(&fbw, &fbh);
      blit.toScreen(s.renderer.executor().texture("output"), s.renderer.width(),
                    s.renderer.height(), fbw, fbh);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      handleKeys(s, glfw);
      handleCameraMouse(s);
      if (s.showUi) drawUi(s, blit);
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
    if (exitCode == 0 && !s.errors.empty() && args.frames > 0) {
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
