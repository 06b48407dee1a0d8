#pragma once

#include <chrono>
#include <cstdint>

namespace wsdf::daemon {

/// At most one log line per period for one kind of event from external input, with the number of events
/// that were not logged in between ("... (12 more suppressed)"). Not thread-safe.
class LogRateLimiter {
 public:
  explicit LogRateLimiter(std::chrono::steady_clock::duration period = std::chrono::seconds(10))
      : period_(period) {}

  /// True when this event may be logged; then `*suppressed` is the count of events not logged since the last
  /// one that was. False (and the event counted) otherwise.
  bool Allow(std::uint64_t* suppressed) {
    const auto now = std::chrono::steady_clock::now();
    if (logged_once_ && now - last_logged_ < period_) {
      ++suppressed_;
      return false;
    }
    logged_once_ = true;
    last_logged_ = now;
    *suppressed = suppressed_;
    suppressed_ = 0;
    return true;
  }

 private:
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point last_logged_{};
  bool logged_once_ = false;
  std::uint64_t suppressed_ = 0;
};

}  // namespace wsdf::daemon
