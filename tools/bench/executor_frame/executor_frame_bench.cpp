// The executor's CPU cost per frame for a 50-pass plan (issue 10, section 5).
//
// The chain is 50 effects that each expand to one pass (negative, color_grade, tint_gradient,
// box_blur with one iteration, vignette, in turn), unfused, so the plan runs 50 effect passes and
// the present pass. It runs on the headless EGL context at 16x16 on a noise input, so the pixel
// work is negligible and what a frame costs is the CPU work of issuing it: our code (binding
// textures, samplers and uniforms, dispatching) and the driver's (on llvmpipe that includes
// running each tiny dispatch or draw). Benchmarks, each in compute and in fragment mode:
//   BM_Frame        runFrame() then glFinish(): wall time of a whole frame, driver included.
//   BM_Submit       runFrame() only; the glFinish() that drains the frame runs with the timer
//                   paused, so the time is what issuing the frame costs the calling thread.
// How much of that is our own code, rather than the driver's, is read from a profile
// (docs/benchmarks.md, "Executor: CPU time per frame", gives the perf command). Run:
//   executor_frame_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "engine/gl/chain_renderer.h"
#include "engine/gl/context.h"

namespace {

constexpr int kEffects = 50;
constexpr int kSize = 16;

std::string chainText() {
  static const char* const kCycle[] = {
      R"({"effect": "negative", "params": {"amount": 0.5}})",
      R"({"effect": "color_grade", "params": {"contrast": 1.1}})", R"({"effect": "tint_gradient"})",
      R"({"effect": "box_blur", "params": {"radius": 1, "iterations": 1}})",
      R"({"effect": "vignette"})"};
  std::string text = R"({"effects": [)";
  for (int i = 0; i < kEffects; ++i) text += std::string(i ? ", " : "") + kCycle[i % 5];
  return text + R"(], "output_format": "rgba16f"})";
}

fx::Image noise(int w, int h) {
  fx::Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> dist(0.0f, 4.0f);
  for (float& v : img.rgba) v = dist(rng);
  return img;
}

// A renderer with the chain loaded in `mode`, or null after printing why not.
std::unique_ptr<fx::gl::ChainRenderer> load(fx::effect::PassMode mode) {
  fx::gl::RenderSettings settings;
  settings.width = settings.height = kSize;
  settings.inputImage = noise(kSize, kSize);
  settings.expand.mode = mode;
  settings.expand.fuse = false;
  settings.timers = false;
  settings.searchPath = {std::string(FXGRAPH_SOURCE_DIR) + "/effects"};
  auto renderer = std::make_unique<fx::gl::ChainRenderer>();
  fx::Status st =
      renderer->load(fx::effect::ChainSource::text(chainText(), "executor_frame_bench"), settings);
  if (!st) {
    std::fprintf(stderr, "%s\n", fx::formatErrors(st.errors()).c_str());
    return nullptr;
  }
  // Drivers finish linking programs and building state on first use: not part of a frame.
  for (int k = 0; k < 5; ++k) renderer->executor().runFrame({});
  glFinish();
  return renderer;
}

// Renderers by mode, destroyed in main() while the context is still current.
std::map<fx::effect::PassMode, std::unique_ptr<fx::gl::ChainRenderer>> loaded;

// The renderer of `mode`, loaded on first use, so that a filtered run prepares only what it runs;
// null after printing why it could not load.
fx::gl::ChainRenderer* renderer(fx::effect::PassMode mode) {
  auto it = loaded.find(mode);
  if (it == loaded.end()) it = loaded.emplace(mode, load(mode)).first;
  return it->second.get();
}

void counters(benchmark::State& state, fx::gl::ChainRenderer& r) {
  int live = 0;
  for (const fx::graph::PlanPass& p : r.plan().passes) live += !p.culled;
  state.counters["passes"] = live;
  state.counters["programs"] = double(r.executor().stats().programs);
}

void frame(benchmark::State& state, fx::effect::PassMode mode) {
  fx::gl::ChainRenderer* r = renderer(mode);
  if (!r) {
    state.SkipWithError("the chain did not load");
    return;
  }
  fx::gl::FrameInputs inputs;
  for (auto _ : state) {
    r->executor().runFrame(inputs);
    glFinish();
  }
  counters(state, *r);
}

void submit(benchmark::State& state, fx::effect::PassMode mode) {
  fx::gl::ChainRenderer* r = renderer(mode);
  if (!r) {
    state.SkipWithError("the chain did not load");
    return;
  }
  fx::gl::FrameInputs inputs;
  glFinish();
  for (auto _ : state) {
    r->executor().runFrame(inputs);
    state.PauseTiming();
    glFinish();
    state.ResumeTiming();
  }
  counters(state, *r);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  auto ctx = fx::gl::HeadlessContext::create({"auto", false});
  if (!ctx) {
    std::fprintf(stderr, "%s\n", fx::errorText(ctx).c_str());
    return 1;
  }
  std::printf("GL_RENDERER %s\n", ctx.value()->info().renderer.c_str());
  const std::pair<const char*, fx::effect::PassMode> modes[] = {
      {"compute", fx::effect::PassMode::compute}, {"fragment", fx::effect::PassMode::fragment}};
  for (const auto& [name, mode] : modes) {
    benchmark::RegisterBenchmark((std::string("BM_Frame/") + name).c_str(), frame, mode)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("BM_Submit/") + name).c_str(), submit, mode)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  loaded.clear();
  benchmark::Shutdown();
  return 0;
}
