#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <spdlog/logger.h>

namespace wsdf::runtime {

/// Options of RateLimitedLogger.
struct RateLimitOptions {
  /// Messages of one category logged per window; the rest are counted and suppressed.
  std::uint32_t burst = 5;
  /// Length of the window, seconds.
  double window_s = 10.0;
};

/// Logs errors caused by external input (garbage datagrams, malformed CAN frames, bad requests) so that a
/// flood cannot fill the journal: per category, at most `burst` messages per window; the next message
/// logged after suppression says how many were suppressed. Times are passed in (steady clock), so tests
/// are deterministic. Thread-safe.
class RateLimitedLogger {
 public:
  using Clock = std::chrono::steady_clock;

  RateLimitedLogger(std::shared_ptr<spdlog::logger> logger, const RateLimitOptions& options);

  /// Logs `message` under `category` at `level` unless the category is over its budget. True if logged.
  bool Log(spdlog::level::level_enum level, const std::string& category, const std::string& message,
           Clock::time_point now = Clock::now());

  /// Messages suppressed so far, over all categories.
  std::uint64_t suppressed_total() const;

 private:
  struct Category {
    Clock::time_point window_start{};
    std::uint32_t logged_in_window = 0;
    std::uint64_t suppressed_since_logged = 0;
  };

  std::shared_ptr<spdlog::logger> logger_;
  RateLimitOptions options_;
  mutable std::mutex mutex_;
  std::map<std::string, Category> categories_;
  std::uint64_t suppressed_total_ = 0;
};

}  // namespace wsdf::runtime
