#include "tools/replay/replay_clock.h"

#include <algorithm>
#include <cassert>
#include <thread>

namespace wsdf::replay {

ReplayClock::ReplayClock(double speed, const std::atomic<bool>* stop) : speed_(speed), stop_(stop) {
  assert(speed >= 0.0);
}

void ReplayClock::Start(SensorTime log_t0) {
  assert(!started_);
  started_ = true;
  log_t0_ = log_t0;
  steady_t0_ = std::chrono::steady_clock::now();
  realtime_t0_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
}

std::chrono::nanoseconds ReplayClock::Wait(SensorTime log) {
  assert(started_);
  if (speed_ <= 0.0) return std::chrono::nanoseconds(0);
  const auto offset = std::chrono::nanoseconds(static_cast<std::int64_t>(
      static_cast<double>(std::max<std::int64_t>(0, (log - log_t0_).count())) / speed_));
  const std::chrono::steady_clock::time_point deadline = steady_t0_ + offset;
  constexpr auto kSlice = std::chrono::milliseconds(20);
  auto now = std::chrono::steady_clock::now();
  while (now < deadline && !stop_->load(std::memory_order_relaxed)) {
    std::this_thread::sleep_until(std::min(deadline, now + kSlice));
    now = std::chrono::steady_clock::now();
  }
  return now > deadline ? std::chrono::duration_cast<std::chrono::nanoseconds>(now - deadline)
                        : std::chrono::nanoseconds(0);
}

void ReplayClock::AddSample(SensorTime log) {
  const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::system_clock::now().time_since_epoch())
                                  .count();
  const std::int64_t log_ns = log.time_since_epoch().count();
  // Keep both columns non-decreasing (a realtime clock step back, equal stamps).
  if (!samples_.empty() && (now_ns < samples_.back().first || log_ns < samples_.back().second)) return;
  samples_.emplace_back(now_ns, log_ns);
}

ReplayTimeMap ReplayClock::time_map() const {
  return ReplayTimeMap{realtime_t0_ns_, log_t0_.time_since_epoch().count(), speed_ > 0.0 ? speed_ : 1.0,
                       samples_};
}

}  // namespace wsdf::replay
