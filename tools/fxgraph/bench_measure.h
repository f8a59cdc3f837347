// GPU timing of a prepared chain, shared by `fxgraph bench` and `fxgraph frontier`: warm-up
// frames, then N timed frames, and each pass's median time with its bytes (docs/benchmarks.md,
// "Method").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/image.h"
#include "engine/core/screen_rect.h"
#include "engine/gl/executor.h"

namespace fx::cli {

struct PassTiming {
  std::string name, mode;
  graph::PassKind kind = graph::PassKind::fullscreen;
  int width = 0, height = 0;
  double ms = 0;
  uint64_t bytes = 0;
  std::optional<PixelRect> bounds;  // a bounded pass: the rectangle it ran on
};

struct RunTiming {
  std::string label;
  std::vector<PassTiming> passes;
  double totalMs = 0;  // sum of the pass medians
  double frameMs = 0;  // median wall time of a whole frame, glFinish to glFinish
};

[[nodiscard]] double median(std::vector<double> v);

// Uniform noise in [lo, hi) in every channel, the same for every call: smooth images compress in
// hardware and inflate bandwidth (docs/gl-notes.md, "Benchmark on noise").
[[nodiscard]] Image noiseImage(int width, int height, float lo = 0.0f, float hi = 4.0f);

// Runs 5 warm-up frames, then `frames` timed ones, and reads every pass's median. `frame(t)`
// renders one frame at time t through `ex`. Where the driver's timers read (almost) 0, as
// llvmpipe's do for compute, or more than the frames took, the passes are timed on the CPU
// instead and the label says so.
[[nodiscard]] RunTiming measure(gl::Executor& ex, const std::function<void(double)>& frame,
                                int frames, const std::string& label);

[[nodiscard]] double gbps(uint64_t bytes, double ms);

// "x bound": a pass's time over the time its bytes take at the same-run copy bandwidth, so 1.0
// is as fast as memory allows and 3.0 leaves two thirds of the time to be won.
[[nodiscard]] double xBound(uint64_t bytes, double ms, double copyGbps);

}  // namespace fx::cli
