#include "app/timing_history.h"

namespace fx::viewer {

void TimingHistory::push(std::deque<float>& d, double v) const {
  d.push_back(float(v));
  while (d.size() > window_) d.pop_front();
}

double TimingHistory::average(const std::deque<float>& d) {
  if (d.empty()) return 0.0;
  double sum = 0.0;
  for (float v : d) sum += double(v);
  return sum / double(d.size());
}

void TimingHistory::addPass(const std::string& pass, double ms) { push(passes_[pass], ms); }

void TimingHistory::addFrame(double gpuMs, double cpuMs) {
  push(frames_, gpuMs);
  push(cpu_, cpuMs);
}

double TimingHistory::passAverage(const std::string& pass) const {
  auto it = passes_.find(pass);
  return it == passes_.end() ? 0.0 : average(it->second);
}

void TimingHistory::clear() {
  passes_.clear();
  frames_.clear();
  cpu_.clear();
}

}  // namespace fx::viewer
