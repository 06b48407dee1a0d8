#pragma once

#include <chrono>

namespace wsdf::runtime {

/// CPU use of this process (user + system time of all threads, getrusage) over wall time, as a fraction of
/// one core: since construction and since the previous Sample(). Not thread-safe (the supervisor's).
class ProcessCpuMeter {
 public:
  ProcessCpuMeter();

  /// CPU fraction of one core since the previous call (or construction).
  double Sample();
  /// CPU fraction of one core since construction.
  double SinceStart() const;

 private:
  static double CpuSeconds();

  std::chrono::steady_clock::time_point start_wall_, last_wall_;
  double start_cpu_s_ = 0.0, last_cpu_s_ = 0.0;
};

}  // namespace wsdf::runtime
