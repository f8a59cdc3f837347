#include "tools/fxgraph/bench_measure.h"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <random>

namespace fx::cli {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

Image noiseImage(int width, int height, float lo, float hi) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(size_t(width) * size_t(height) * 4);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> dist(lo, hi);
  for (float& v : img.rgba) v = dist(rng);
  return img;
}

RunTiming measure(gl::Executor& ex, const std::function<void(double)>& frame, int frames,
                  const std::string& label) {
  for (int f = 0; f < 5; ++f) frame(f / 60.0);
  glFinish();
  ex.timers().reset(int(ex.passes().size()));
  ex.setWallTiming(false);
  std::vector<double> frameMs;
  for (int f = 0; f < frames; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    frame(f / 60.0);
    glFinish();
    frameMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  ex.timers().collectAll();
  RunTiming run;
  run.label = label;
  run.frameMs = median(frameMs);
  // llvmpipe's timer queries read (almost) 0 for compute work, and for its scene pass a value
  // far longer than the whole frame. Passes that ran inside a frame cannot add up to much more
  // than its wall time, nor to far less: then the timers are not seeing the work, and passes
  // are timed on the CPU instead.
  double gpuSum = 0;
  for (size_t k = 0; k < ex.passes().size(); ++k) gpuSum += median(ex.timers().samplesMs(int(k)));
  const bool zeros = gpuSum < 0.1 * run.frameMs;
  const bool implausible = gpuSum > 2.0 * run.frameMs;
  const bool wall = zeros || implausible;
  if (wall) {
    ex.setWallTiming(true);
    for (int f = 0; f < frames; ++f) frame(f / 60.0);
  }
  for (size_t k = 0; k < ex.passes().size(); ++k) {
    const gl::PassInfo& p = ex.passes()[k];
    PassTiming t;
    t.name = p.name;
    t.kind = ex.planPass(k).kind;
    t.mode = std::string(graph::passModeName(p.mode));
    t.width = p.width;
    t.height = p.height;
    t.bytes = p.bytesRead + p.bytesWritten;
    // A bounded effect pass of a masked or area entry touches only its rectangle (its composite
    // copies the whole previous value, so it keeps the full count).
    bool composite = false;
    const PixelRect b = ex.passBounds(int(k), &composite);
    if (!composite && p.width > 0 && p.height > 0 && b != fullRect(p.width, p.height)) {
      t.bounds = b;
      t.bytes = uint64_t(double(t.bytes) * b.width() * b.height() / (double(p.width) * p.height));
    }
    t.ms = median(wall ? ex.wallSamplesMs(int(k)) : ex.timers().samplesMs(int(k)));
    run.totalMs += t.ms;
    run.passes.push_back(t);
  }
  if (wall)
    run.label += zeros ? " (wall time per pass: GPU timers read 0)"
                       : " (wall time per pass: GPU timers read more than the frame took)";
  return run;
}

double gbps(uint64_t bytes, double ms) { return ms > 0 ? double(bytes) / (ms * 1e6) : 0.0; }

double xBound(uint64_t bytes, double ms, double copyGbps) {
  return bytes > 0 && copyGbps > 0 ? ms / (double(bytes) / (copyGbps * 1e6)) : 0.0;
}

}  // namespace fx::cli
