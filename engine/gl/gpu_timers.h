// Per-pass GPU time from GL_TIME_ELAPSED queries, read back without stalling: each frame uses
// its own slot of a ring, and a slot's results are collected only once the GPU has them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fx::gl {

class GpuTimers {
 public:
  static constexpr int kFramesInFlight = 4;

  GpuTimers() = default;
  GpuTimers(const GpuTimers&) = delete;
  GpuTimers& operator=(const GpuTimers&) = delete;
  ~GpuTimers();

  // Resizes for `passes` timed passes per frame; drops pending results.
  void reset(int passes);
  // Starts a frame: collects any finished slot and claims the next one.
  void beginFrame();
  void begin(int pass);
  void end();
  // Blocks until every issued query has its result (for benchmarks, after the timed frames).
  void collectAll();

  // Latest collected time of each pass in milliseconds (-1 until one is available).
  [[nodiscard]] const std::vector<double>& latestMs() const { return latest_; }
  // Every collected time of `pass` since reset(), in milliseconds.
  [[nodiscard]] const std::vector<double>& samplesMs(int pass) const {
    return samples_[size_t(pass)];
  }

 private:
  void collect(int slot, bool wait);

  int passes_ = 0;
  int slot_ = -1;
  std::vector<uint32_t> queries_;  // kFramesInFlight * passes_
  std::vector<bool> issued_;       // per query
  std::vector<double> latest_;
  std::vector<std::vector<double>> samples_;
};

}  // namespace fx::gl
