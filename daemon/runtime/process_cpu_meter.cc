#include "daemon/runtime/process_cpu_meter.h"

#include <sys/resource.h>

namespace wsdf::runtime {

ProcessCpuMeter::ProcessCpuMeter()
    : start_wall_(std::chrono::steady_clock::now()),
      last_wall_(start_wall_),
      start_cpu_s_(CpuSeconds()),
      last_cpu_s_(start_cpu_s_) {}

double ProcessCpuMeter::CpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double ProcessCpuMeter::Sample() {
  const auto now = std::chrono::steady_clock::now();
  const double cpu_s = CpuSeconds();
  const double wall_s = std::chrono::duration<double>(now - last_wall_).count();
  const double fraction = wall_s > 0.0 ? (cpu_s - last_cpu_s_) / wall_s : 0.0;
  last_wall_ = now;
  last_cpu_s_ = cpu_s;
  return fraction;
}

double ProcessCpuMeter::SinceStart() const {
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_wall_).count();
  return wall_s > 0.0 ? (CpuSeconds() - start_cpu_s_) / wall_s : 0.0;
}

}  // namespace wsdf::runtime
