// The soak (docs/reliability.md, "Soak"): many frames of a chain on the default scene's
// animation, with NaN and Inf injected into scene.color every K frames by the chain's first
// effect (tools/soak/effects/inject_nonfinite). After each injection frame the output must be
// finite again, and the process's resident memory and the executor's GL object counts must stay
// flat. Prints one line per report interval and a summary; exit 1 when a check fails.
//   soak [--chain FILE] [--frames N] [--size WxH] [--every K] [--report N]
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "engine/gl/context.h"
#include "engine/gl/scene/scene_chain_renderer.h"

namespace {

struct Args {
  std::string chain = std::string(FXGRAPH_SOURCE_DIR) + "/tools/soak/soak.json";
  int frames = 10000, width = 64, height = 36, every = 100, report = 1000;
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (!v) return false;
    ++i;
    if (arg == "--chain")
      a.chain = v;
    else if (arg == "--frames")
      a.frames = std::atoi(v);
    else if (arg == "--every")
      a.every = std::atoi(v);
    else if (arg == "--report")
      a.report = std::atoi(v);
    else if (arg != "--size" || std::sscanf(v, "%dx%d", &a.width, &a.height) != 2)
      return false;
  }
  return a.frames > 0 && a.every > 0 && a.report > 0 && a.width > 0 && a.height > 0;
}

// Resident memory in KiB, from /proc/self/statm (pages).
long residentKiB() {
  std::ifstream in("/proc/self/statm");
  long size = 0, resident = 0;
  in >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

size_t nonFinite(const fx::Image& img) {
  size_t n = 0;
  for (float v : img.rgba) n += std::isfinite(v) ? 0 : 1;
  return n;
}

bool sameCounts(const fx::gl::ExecutorStats& a, const fx::gl::ExecutorStats& b) {
  return a.textures == b.textures && a.programs == b.programs && a.framebuffers == b.framebuffers &&
         a.samplers == b.samplers && a.textureAllocations == b.textureAllocations &&
         a.programCompiles == b.programCompiles;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parse(argc, argv, args)) {
    std::fprintf(stderr,
                 "usage: soak [--chain FILE] [--frames N] [--size WxH] [--every K] [--report N]\n");
    return 2;
  }
  auto context = fx::gl::HeadlessContext::create();
  if (!context) return std::fputs(fx::formatErrors(context.errors()).c_str(), stderr), 1;
  fx::gl::SceneRenderSettings settings;
  settings.render.width = args.width;
  settings.render.height = args.height;
  settings.render.timers = false;
  fx::gl::SceneChainRenderer renderer;
  if (fx::Status st = renderer.load(args.chain, settings); !st)
    return std::fputs(fx::formatErrors(st.errors()).c_str(), stderr), 1;

  const double dt = 1.0 / 60.0;
  // The baseline is taken after the first report interval: allocations of the first frames
  // (driver caches, the first history frames) are not a leak.
  long baseKiB = 0, peakKiB = 0;
  fx::gl::ExecutorStats baseCounts;
  size_t badFrames = 0, injected = 0, countChanges = 0;
  for (int f = 0; f < args.frames; ++f) {
    renderer.renderFrame(f * dt, dt);
    auto out = renderer.executor().readImage(fx::graph::kOutput);
    if (!out) return std::fputs(fx::formatErrors(out.errors()).c_str(), stderr), 1;
    const bool injection = f > 0 && f % args.every == 0;
    injected += injection ? 1 : 0;
    const size_t bad = nonFinite(out.value());
    if (bad && !injection && badFrames++ < 10)
      std::printf("frame %d: %zu non-finite output values after an injection\n", f, bad);
    const fx::gl::ExecutorStats counts = renderer.executor().stats();
    const long kib = residentKiB();
    if (f + 1 == std::min(args.report, args.frames)) baseKiB = kib, baseCounts = counts;
    if (f + 1 > args.report) {
      peakKiB = std::max(peakKiB, kib);
      countChanges += sameCounts(counts, baseCounts) ? 0 : 1;
    }
    if ((f + 1) % args.report == 0)
      std::printf("frame %6d: rss %ld KiB, %zu textures, %zu programs, %zu framebuffers\n", f + 1,
                  kib, counts.textures, counts.programs, counts.framebuffers);
  }
  const long growth = peakKiB > 0 ? peakKiB - baseKiB : 0;
  std::printf(
      "%d frames at %dx%d, %zu injections: %zu frames with non-finite output after an "
      "injection, rss %ld KiB at frame %d, peak growth %ld KiB after it, GL object "
      "counts changed on %zu frames\n",
      args.frames, args.width, args.height, injected, badFrames, baseKiB,
      std::min(args.report, args.frames), growth, countChanges);
  // 4 MiB of slack: the 500-frame run grows about 2 MiB between frames 100 and 300 (the
  // allocator's and the driver's pools) and is flat after; a leak of 10 KiB a frame fails it.
  constexpr long kRssSlackKiB = 4096;
  const bool ok = badFrames == 0 && countChanges == 0 && growth <= kRssSlackKiB;
  std::printf("%s\n", ok ? "soak: ok" : "soak: FAILED");
  return ok ? 0 : 1;
}
