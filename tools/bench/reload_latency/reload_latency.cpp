// Hot-reload latency: from a file save to the end of the first frame rendered with the change,
// in a render loop that calls HotReloader::update() once per frame, as the viewer does.
// Cases: a single-pass GLSL edit (negative.glsl) and an effect JSON edit (negative's default
// amount), on copies of effects/ in a temp folder, the default chain's effects + negative on a
// noise input (--light: negative alone, so the frame itself costs little). Prints each case's
// median, min and max over --runs saves, the medians of its parts (wait: save -> the update()
// that sees it; reload: that update(); frame: the first frame with the change), and how many
// reloads only refreshed uniforms (an edit of a default value needs no prepare).
// --cycles N then runs N more reloads (GLSL + JSON edits, a broken one every 10th) with a
// frame each and checks the GL object counts equal those after the first.
// --full-prepare re-prepares on every reload (as before uniform-only reloads), for comparison;
// --settle MS sets the watcher's settle time after a completed write (default 5).
//   reload_latency [--size WxH] [--runs N] [--debounce MS] [--settle MS] [--polling] [--light]
//                  [--full-prepare] [--cycles N]
#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "engine/gl/context.h"
#include "engine/gl/hot_reload.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

struct Stats {
  double median = 0, min = 0, max = 0;
};
Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}

// One save's latency, in parts: waiting (save -> the update() that sees it: the rest of the
// frame in flight plus the debounce), reload (that update()), frame (the first frame with it).
struct Sample {
  double total = 0, wait = 0, reload = 0, frame = 0;
  bool uniformsOnly = false;
};

// One save at a random point of a frame (as an editor's save lands in a running viewer), then
// frames until one rendered with it.
Sample measure(fx::gl::HotReloader& hr, const fs::path& file, const std::string& text,
               double frameMs, std::mt19937& rng) {
  const auto delay = std::chrono::microseconds(
      int64_t(std::uniform_real_distribution<double>(0.0, frameMs * 1000.0)(rng)));
  Clock::time_point saved;
  std::thread writer([&] {
    std::this_thread::sleep_for(delay);
    saved = Clock::now();
    write(file, text);
  });
  for (;;) {
    const Clock::time_point before = Clock::now();
    fx::gl::HotReloadResult r = hr.update();
    const Clock::time_point reloaded = Clock::now();
    hr.renderer().renderFrame(0.0, 1.0 / 60.0);
    glFinish();
    if (r.reloaded) {  // only the writer changes files, so it has saved by now
      writer.join();
      if (!r.ok) std::fprintf(stderr, "%s\n", fx::formatErrors(hr.errors()).c_str());
      const Clock::time_point end = Clock::now();
      return {ms(end - saved), ms(before - saved), ms(reloaded - before), ms(end - reloaded),
              r.uniformsOnly};
    }
  }
}

// The chain-file target, optionally without uniform-only reloads (--full-prepare).
class FullPrepareTarget : public fx::gl::ChainFileTarget {
 public:
  FullPrepareTarget(fx::gl::ChainRenderer& renderer, std::string chain,
                    fx::gl::RenderSettings settings, bool always)
      : ChainFileTarget(renderer, std::move(chain), std::move(settings)), always_(always) {}
  [[nodiscard]] fx::Status reload(const fx::gl::ReloadRequest& request,
                                  bool* uniformsOnly) override {
    fx::gl::ReloadRequest r = request;
    r.texturesChanged = r.texturesChanged || always_;  // only a prepare may follow
    return ChainFileTarget::reload(r, uniformsOnly);
  }

 private:
  bool always_;
};

double frameTime(fx::gl::ChainRenderer& renderer) {
  const Clock::time_point t0 = Clock::now();
  for (int k = 0; k < 10; ++k) renderer.renderFrame(0.0, 1.0 / 60.0);
  glFinish();
  return ms(Clock::now() - t0) / 10;
}

}  // namespace

int main(int argc, char** argv) {
  int width = 640, height = 360, runs = 15, debounce = 40, settle = 5, cycles = 0;
  bool polling = false, light = false, fullPrepare = false;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--size") && k + 1 < argc) {
      std::sscanf(argv[++k], "%dx%d", &width, &height);
    } else if (!std::strcmp(argv[k], "--runs") && k + 1 < argc) {
      runs = std::atoi(argv[++k]);
    } else if (!std::strcmp(argv[k], "--debounce") && k + 1 < argc) {
      debounce = std::atoi(argv[++k]);
    } else if (!std::strcmp(argv[k], "--settle") && k + 1 < argc) {
      settle = std::atoi(argv[++k]);
    } else if (!std::strcmp(argv[k], "--full-prepare")) {
      fullPrepare = true;
    } else if (!std::strcmp(argv[k], "--polling")) {
      polling = true;
    } else if (!std::strcmp(argv[k], "--cycles") && k + 1 < argc) {
      cycles = std::atoi(argv[++k]);
    } else if (!std::strcmp(argv[k], "--light")) {
      light = true;
    } else {
      std::fprintf(stderr,
                   "usage: reload_latency [--size WxH] [--runs N] [--debounce MS] [--settle MS] "
                   "[--polling] [--light] [--full-prepare] [--cycles N]\n");
      return 2;
    }
  }
  auto ctx = fx::gl::HeadlessContext::create({"auto", false});
  if (!ctx) {
    std::fprintf(stderr, "%s\n", fx::errorText(ctx).c_str());
    return 1;
  }
  const fs::path repo = FXGRAPH_SOURCE_DIR;
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("fx_reload_bench_" + std::to_string(rd()));
  fs::create_directories(dir);
  fs::copy(repo / "effects", dir / "effects", fs::copy_options::recursive);
  if (light)
    write(dir / "chain.json", R"({"effects": [{"effect": "negative"}]})");
  else
    write(dir / "chain.json", R"({"effects": [
    {"effect": "bloom", "params": {"threshold": 1.0, "intensity": 0.35, "levels": 5}},
    {"effect": "color_grade", "params": {"lut": ")" +
                                  (repo / "assets/luts/warm_33.cube").string() + R"("}},
    {"effect": "tint_gradient"}, {"effect": "tonemap"}, {"effect": "negative"}]})");

  fx::gl::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.inputImage.width = width;
  settings.inputImage.height = height;
  settings.inputImage.rgba.resize(size_t(width) * size_t(height) * 4);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> noise(0.0f, 2.0f);
  for (float& v : settings.inputImage.rgba) v = noise(rng);
  settings.searchPath = {(dir / "effects").string()};
  settings.timers = false;
  fx::gl::ChainRenderer renderer;
  FullPrepareTarget target(renderer, (dir / "chain.json").string(), settings, fullPrepare);
  fx::gl::HotReloader hr(target, {polling ? fx::WatchBackend::polling : fx::WatchBackend::automatic,
                                  debounce, settle});
  if (fx::Status st = hr.load(); !st) {
    std::fprintf(stderr, "%s\n", fx::formatErrors(st.errors()).c_str());
    return 1;
  }
  (void)frameTime(renderer);  // warm up
  const double frameMs = frameTime(renderer);

  const fs::path glsl = dir / "effects/negative/negative.glsl";
  const fs::path json = dir / "effects/negative/effect.json";
  const std::string glslText = readText(glsl), jsonText = readText(json);
  std::vector<Sample> glslRuns, jsonRuns;
  for (int k = 0; k < runs; ++k) {
    // Each save differs from every earlier one, so the program cache cannot answer it.
    std::string g = glslText;
    g.replace(g.find("amount"), 6, "amount * " + std::to_string(0.5 + 0.01 * k));
    glslRuns.push_back(measure(hr, glsl, g, frameMs, rng));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::string j = jsonText;
    j.replace(j.find("\"default\": 1.0"), 14, "\"default\": " + std::to_string(0.5 + 0.01 * k));
    jsonRuns.push_back(measure(hr, json, j, frameMs, rng));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  fx::gl::ExecutorStats first, last;
  int failed = 0;
  for (int k = 0; k < cycles; ++k) {
    const bool broken = k % 10 == 9;
    write(glsl, broken ? std::string("vec4 effect(vec2 uv, ivec2 pixel) { return x; }\n")
                       : (k % 2 ? glslText : glslText + "// edit\n"));
    write(json, k % 2 ? jsonText : jsonText + "\n");
    failed += hr.reload({glsl.string(), json.string()}).ok ? 0 : 1;
    renderer.renderFrame(0.0, 1.0 / 60.0);
    (k == 0 ? first : last) = renderer.executor().stats();
  }
  glFinish();
  std::error_code ec;
  fs::remove_all(dir, ec);

  std::printf("renderer: %s; %s chain; %dx%d; %d runs; debounce %d ms, settle %d ms; %s%s\n",
              ctx.value()->info().renderer.c_str(), light ? "negative-only" : "default+negative",
              width, height, runs, debounce, settle,
              hr.watcher().usingInotify() ? "inotify" : "polling",
              fullPrepare ? "; full prepare on every reload" : "");
  std::printf("frame without reload: %.1f ms\n", frameMs);
  auto row = [](const char* name, const std::vector<Sample>& samples) {
    std::vector<double> total, wait, reload, frame;
    int uniformsOnly = 0;
    for (const Sample& r : samples) {
      total.push_back(r.total), wait.push_back(r.wait), reload.push_back(r.reload);
      frame.push_back(r.frame), uniformsOnly += r.uniformsOnly ? 1 : 0;
    }
    const Stats t = stats(total);
    std::printf(
        "%-22s save->frame median %.1f ms (min %.1f, max %.1f); medians: wait %.1f, reload "
        "%.1f, frame %.1f ms; uniforms only %d/%zu\n",
        name, t.median, t.min, t.max, stats(wait).median, stats(reload).median, stats(frame).median,
        uniformsOnly, samples.size());
  };
  row("single-pass GLSL edit", glslRuns);
  row("effect JSON edit", jsonRuns);
  if (cycles > 1) {
    const bool flat = first.textures == last.textures && first.programs == last.programs &&
                      first.framebuffers == last.framebuffers && first.samplers == last.samplers;
    std::printf(
        "%d reload cycles (%d broken): textures %zu -> %zu, programs %zu -> %zu, "
        "framebuffers %zu -> %zu, samplers %zu -> %zu: %s\n",
        cycles, failed, first.textures, last.textures, first.programs, last.programs,
        first.framebuffers, last.framebuffers, first.samplers, last.samplers,
        flat ? "flat" : "LEAK");
    if (!flat) return 1;
  }
  return 0;
}
