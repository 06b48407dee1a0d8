#include "daemon/runtime/latency_recorder.h"

#include <algorithm>

namespace wsdf::runtime {

LatencyRecorder::LatencyRecorder(std::size_t window) : ring_ms_(window > 0 ? window : 1, 0.0) {}

void LatencyRecorder::Add(double latency_ms) {
  std::lock_guard lock(mutex_);
  ring_ms_[next_] = latency_ms;
  next_ = (next_ + 1) % ring_ms_.size();
  ++count_;
}

LatencySummary LatencyRecorder::Summary() const {
  std::vector<double> samples;
  LatencySummary summary;
  {
    std::lock_guard lock(mutex_);
    summary.count = count_;
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(count_, ring_ms_.size()));
    samples.assign(ring_ms_.begin(), ring_ms_.begin() + static_cast<std::ptrdiff_t>(n));
  }
  if (samples.empty()) return summary;
  std::sort(samples.begin(), samples.end());
  const auto at = [&](double q) {
    return samples[std::min(samples.size() - 1,
                            static_cast<std::size_t>(q * static_cast<double>(samples.size())))];
  };
  summary.p50_ms = at(0.5);
  summary.p99_ms = at(0.99);
  summary.max_ms = samples.back();
  return summary;
}

}  // namespace wsdf::runtime
