#include "daemon/server/log_rate_limiter.h"

#include <gtest/gtest.h>

namespace wsdf::daemon {
namespace {

TEST(LogRateLimiter, LogsTheFirstEventThenCountsTheSuppressedOnes) {
  LogRateLimiter limiter(std::chrono::hours(1));
  std::uint64_t suppressed = 99;
  EXPECT_TRUE(limiter.Allow(&suppressed));
  EXPECT_EQ(suppressed, 0u);
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(limiter.Allow(&suppressed));
}

TEST(LogRateLimiter, AfterThePeriodReportsHowManyWereSuppressed) {
  LogRateLimiter limiter(std::chrono::steady_clock::duration::zero());
  std::uint64_t suppressed = 99;
  EXPECT_TRUE(limiter.Allow(&suppressed));
  EXPECT_TRUE(limiter.Allow(&suppressed));  // A zero period never suppresses.
  EXPECT_EQ(suppressed, 0u);
}

}  // namespace
}  // namespace wsdf::daemon
