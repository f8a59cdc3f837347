// Rolling GPU times for the timing panel: a fixed window of samples per pass plus the frame
// total, kept as plain data so the averaging is testable without a GPU.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

namespace fx::viewer {

class TimingHistory {
 public:
  explicit TimingHistory(size_t window = 240) : window_(window) {}

  void addPass(const std::string& pass, double ms);
  void addFrame(double gpuMs, double cpuMs);

  [[nodiscard]] double passAverage(const std::string& pass) const;
  [[nodiscard]] double frameAverage() const { return average(frames_); }
  [[nodiscard]] double cpuAverage() const { return average(cpu_); }
  // The frame totals, oldest first, as floats for ImGui::PlotLines.
  [[nodiscard]] std::vector<float> framePlot() const { return {frames_.begin(), frames_.end()}; }
  void clear();

 private:
  void push(std::deque<float>& d, double v) const;
  [[nodiscard]] static double average(const std::deque<float>& d);

  size_t window_;
  std::map<std::string, std::deque<float>> passes_;
  std::deque<float> frames_, cpu_;
};

}  // namespace fx::viewer
