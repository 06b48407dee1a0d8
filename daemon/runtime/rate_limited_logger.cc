#include "daemon/runtime/rate_limited_logger.h"

#include <utility>

namespace wsdf::runtime {

RateLimitedLogger::RateLimitedLogger(std::shared_ptr<spdlog::logger> logger, const RateLimitOptions& options)
    : logger_(std::move(logger)), options_(options) {}

bool RateLimitedLogger::Log(spdlog::level::level_enum level, const std::string& category,
                            const std::string& message, Clock::time_point now) {
  std::uint64_t suppressed = 0;
  {
    std::lock_guard lock(mutex_);
    auto [it, inserted] = categories_.try_emplace(category);
    Category& c = it->second;
    const auto window = std::chrono::duration<double>(options_.window_s);
    if (inserted || now - c.window_start >= window) {
      c.window_start = now;
      c.logged_in_window = 0;
    }
    if (c.logged_in_window >= options_.burst) {
      ++c.suppressed_since_logged;
      ++suppressed_total_;
      return false;
    }
    ++c.logged_in_window;
    suppressed = std::exchange(c.suppressed_since_logged, 0);
  }
  if (suppressed > 0) {
    logger_->log(level, "{} ({} similar messages suppressed)", message, suppressed);
  } else {
    logger_->log(level, "{}", message);
  }
  return true;
}

std::uint64_t RateLimitedLogger::suppressed_total() const {
  std::lock_guard lock(mutex_);
  return suppressed_total_;
}

}  // namespace wsdf::runtime
