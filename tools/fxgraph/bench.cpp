// fxgraph bench CHAIN [--size WxH] [--frames N] [--json] [--mode ...] [--baselines]
//               [--scene FILE [--camera N]]
//
// Median GPU time per pass over N frames (GL_TIME_ELAPSED; wall time around glFinish per pass
// where the driver's timers read 0, as llvmpipe's do for compute), bytes read and written per
// pass, effective GB/s, and the same figures for a plain compute copy of the input measured in
// the same run: the card's practical bandwidth. The input is noise unless --input is given,
// since smooth images compress in hardware and inflate bandwidth (docs/gl-notes.md, "Benchmark
// on noise"). With --scene the chain runs on that glTF scene instead (masked and area entries
// need one), scene pass included; the copy baseline still copies noise.
#include <glad/gl.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"
#include "engine/gl/chain_renderer.h"
#include "engine/gl/context.h"
#include "engine/gl/scene/scene_chain_renderer.h"
#include "tools/fxgraph/bench_measure.h"
#include "tools/fxgraph/command.h"
#include "tools/fxgraph/gpu_args.h"
#include "tools/fxgraph/plan_input.h"

namespace fx::cli {
namespace {

struct BenchArgs {
  std::string chain;
  GpuArgs gpu;
  SceneArgs scene;
  int frames = 50;
  bool json = false;
  bool baselines = false;
};

void printRun(const RunTiming& run, double copyGbps) {
  std::printf("\n%s\n", run.label.c_str());
  // The pass column is as wide as the longest name, so long names keep the columns aligned.
  int nameWidth = 28;
  for (const PassTiming& p : run.passes) nameWidth = std::max(nameWidth, int(p.name.size()));
  std::printf("  %-*s %-8s %-11s %10s %12s %9s %8s\n", nameWidth, "pass", "mode", "size",
              "median ms", "bytes", "GB/s", "x bound");
  uint64_t bytes = 0;
  for (const PassTiming& p : run.passes) {
    bytes += p.bytes;
    std::printf("  %-*s %-8s %5dx%-5d %10.4f %12llu %9.1f %7.2fx%s\n", nameWidth, p.name.c_str(),
                p.mode.c_str(), p.width, p.height, p.ms, (unsigned long long)p.bytes,
                gbps(p.bytes, p.ms), xBound(p.bytes, p.ms, copyGbps),
                p.bounds ? ("  bounds " + std::to_string(p.bounds->width()) + "x" +
                            std::to_string(p.bounds->height()))
                               .c_str()
                         : "");
  }
  const double boundMs = copyGbps > 0 ? double(bytes) / (copyGbps * 1e6) : 0.0;
  std::printf(
      "  total %.4f ms (sum of pass medians) against %.4f ms bound (%.2fx); frame %.4f ms "
      "(median wall, with glFinish)\n",
      run.totalMs, boundMs, boundMs > 0 ? run.totalMs / boundMs : 0.0, run.frameMs);
}

nlohmann::json runJson(const RunTiming& run, double copyGbps) {
  nlohmann::json j = {{"label", run.label}, {"total_ms", run.totalMs}, {"frame_ms", run.frameMs}};
  uint64_t bytes = 0;
  for (const PassTiming& p : run.passes) {
    bytes += p.bytes;
    nlohmann::json pj = {{"name", p.name},
                         {"mode", p.mode},
                         {"size", {p.width, p.height}},
                         {"median_ms", p.ms},
                         {"bytes", p.bytes},
                         {"gbps", gbps(p.bytes, p.ms)},
                         {"x_bound", xBound(p.bytes, p.ms, copyGbps)}};
    if (p.bounds)
      pj["bounds"] = {p.bounds->x0, p.bounds->y0, p.bounds->width(), p.bounds->height()};
    j["passes"].push_back(pj);
  }
  j["bound_ms"] = copyGbps > 0 ? double(bytes) / (copyGbps * 1e6) : 0.0;
  return j;
}

int run(const BenchArgs& args) {
  auto context = gl::HeadlessContext::create({"auto", false});
  if (!context) return reportErrors(context.errors());
  gl::RenderSettings settings = args.gpu.settings();
  settings.timers = true;
  if (settings.input.empty()) {
    const int w = settings.width > 0 ? settings.width : 1920;
    const int h = settings.height > 0 ? settings.height : 1080;
    settings.inputImage = noiseImage(w, h, 0.0f, 4.0f);  // HDR-ish, so bloom has work
  }
  // The scene is --scene, else the chain's own "scene", as render has it.
  std::string scenePath = args.scene.scene;
  if (scenePath.empty())
    if (auto chain = effect::readChain(effect::ChainSource::file(args.chain)))
      scenePath = chain->scene;
  std::vector<RunTiming> runs;
  auto add = [&](const std::string& chain, gl::RenderSettings s, const std::string& label) {
    if (!scenePath.empty() && !s.copyOnly) {
      gl::SceneRenderSettings ss = args.scene.settings(args.gpu);
      ss.render.expand.mode = s.expand.mode;
      ss.render.timers = true;
      gl::SceneChainRenderer r;
      if (Status st = r.load(chain, ss); !st)
        return reportChainFailure(effect::ChainSource::file(chain), planScene(scenePath),
                                  st.errors());
      runs.push_back(measure(
          r.executor(), [&](double t) { r.renderFrame(args.scene.time + t, 1 / 60.0); },
          args.frames, label + " on " + scenePath));
      return int(kOk);
    }
    gl::ChainRenderer r;
    if (Status st = r.load(chain, s); !st)
      return s.copyOnly
                 ? reportErrors(st.errors())
                 : reportChainFailure(effect::ChainSource::file(chain), planScene(""), st.errors());
    runs.push_back(measure(
        r.executor(), [&](double t) { r.renderFrame(t, 1 / 60.0); }, args.frames, label));
    return int(kOk);
  };
  if (int rc = add(args.chain, settings, "chain " + args.chain + " (mode " + args.gpu.mode + ")"))
    return rc;
  if (args.baselines) {
    for (const char* mode : {"compute", "fragment"}) {
      gl::RenderSettings s = settings;
      s.expand.mode = mode[0] == 'c' ? effect::PassMode::compute : effect::PassMode::fragment;
      if (int rc = add(args.chain, s, std::string("baseline: every pass as ") + mode)) return rc;
    }
  }
  // The copy baseline: a chain with no effects is one `present` pass, scene.color -> output.
  const std::string copyChain = "<copy>";
  gl::RenderSettings copy = settings;
  copy.expand.mode = effect::PassMode::compute;
  copy.copyOnly = true;
  if (int rc = add(copyChain, copy, "baseline: compute copy rgba16f -> rgba16f")) return rc;
  const RunTiming& copyRun = runs.back();
  const double copyGbps =
      copyRun.passes.empty() ? 0 : gbps(copyRun.passes[0].bytes, copyRun.passes[0].ms);

  const gl::ContextInfo& info = context.value()->info();
  if (args.json) {
    nlohmann::json j = {{"renderer", info.renderer},
                        {"version", info.version},
                        {"frames", args.frames},
                        {"copy_gbps", copyGbps}};
    for (const RunTiming& r : runs) j["runs"].push_back(runJson(r, copyGbps));
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }
  std::printf("GL_RENDERER %s, GL_VERSION %s; %d timed frames after 5 warm-up\n",
              info.renderer.c_str(), info.version.c_str(), args.frames);
  std::printf("copy bandwidth (read + write): %.1f GB/s\n", copyGbps);
  for (const RunTiming& r : runs) printRun(r, copyGbps);
  return kOk;
}

}  // namespace

Command registerBench(CLI::App& root) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* app = root.add_subcommand("bench", "GPU time, bytes and GB/s per pass of a chain");
  app->add_option("CHAIN", args->chain, "Chain file")->required();
  addGpuOptions(*app, args->gpu);
  addSceneOptions(*app, args->scene);
  // Unlike render, bench keeps its noise input unless a scene is named.
  app->get_option("--scene")->description(
      "glTF scene rendered as the scene buffers (needed by masked and area entries); default: "
      "the chain's \"scene\", else none: the input is noise or --input");
  app->add_option("--frames", args->frames, "Timed frames (after 5 warm-up frames)")
      ->check(CLI::Range(1, 100000));
  app->add_flag("--json", args->json, "Print JSON instead of tables");
  app->add_flag("--baselines", args->baselines,
                "Also run every pass as compute and every pass as fragment");
  return Command{app, [args] { return run(*args); }};
}

}  // namespace fx::cli
