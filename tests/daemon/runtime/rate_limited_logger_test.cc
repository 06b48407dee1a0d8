#include "daemon/runtime/rate_limited_logger.h"

#include <sstream>

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

namespace wsdf::runtime {
namespace {

class RateLimitedLoggerTest : public ::testing::Test {
 protected:
  RateLimitedLoggerTest() {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out_);
    sink->set_pattern("%v");
    logger_ = std::make_shared<spdlog::logger>("test", sink);
  }
  std::vector<std::string> Lines() const {
    std::vector<std::string> lines;
    std::istringstream in(out_.str());
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  std::ostringstream out_;
  std::shared_ptr<spdlog::logger> logger_;
};

TEST_F(RateLimitedLoggerTest, SuppressesBeyondTheBurstAndSaysHowManyLater) {
  RateLimitedLogger limited(logger_, RateLimitOptions{2, 10.0});
  const auto t0 = RateLimitedLogger::Clock::time_point{} + std::chrono::hours(1);
  EXPECT_TRUE(limited.Log(spdlog::level::warn, "udp", "bad 1", t0));
  EXPECT_TRUE(limited.Log(spdlog::level::warn, "udp", "bad 2", t0 + std::chrono::seconds(1)));
  for (int i = 0; i < 5; ++i)
    EXPECT_FALSE(limited.Log(spdlog::level::warn, "udp", "bad x", t0 + std::chrono::seconds(2)));
  // Another category has its own budget.
  EXPECT_TRUE(limited.Log(spdlog::level::warn, "can", "can bad", t0 + std::chrono::seconds(2)));
  EXPECT_EQ(limited.suppressed_total(), 5u);
  // A new window: logged again, with the count of what was suppressed.
  EXPECT_TRUE(limited.Log(spdlog::level::warn, "udp", "bad 8", t0 + std::chrono::seconds(10)));
  EXPECT_TRUE(limited.Log(spdlog::level::warn, "udp", "bad 9", t0 + std::chrono::seconds(11)));
  const std::vector<std::string> lines = Lines();
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "bad 1");
  EXPECT_EQ(lines[2], "can bad");
  EXPECT_EQ(lines[3], "bad 8 (5 similar messages suppressed)");
  EXPECT_EQ(lines[4], "bad 9");
}

}  // namespace
}  // namespace wsdf::runtime
