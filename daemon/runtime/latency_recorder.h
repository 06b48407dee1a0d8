#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

namespace wsdf::runtime {

/// Percentiles of one latency, milliseconds.
struct LatencySummary {
  std::uint64_t count = 0;  ///< Samples recorded in total.
  double p50_ms = 0.0;      ///< Over the most recent `window` samples.
  double p99_ms = 0.0;
  double max_ms = 0.0;
};

/// Keeps the most recent latencies in a fixed ring (no allocation after construction) and summarises them.
/// Thread-safe (Add on the real-time thread, Summary from the supervisor or the server).
class LatencyRecorder {
 public:
  explicit LatencyRecorder(std::size_t window = 4096);

  void Add(double latency_ms);
  LatencySummary Summary() const;

 private:
  mutable std::mutex mutex_;
  std::vector<double> ring_ms_;
  std::size_t next_ = 0;
  std::uint64_t count_ = 0;
};

}  // namespace wsdf::runtime
