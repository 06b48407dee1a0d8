#include "daemon/runtime/odometry_wait_buffer.h"

#include <chrono>

#include <gtest/gtest.h>

namespace wsdf::runtime {
namespace {

using Clock = OdometryWaitBuffer::Clock;
using std::chrono::milliseconds;

SensorEvent Frame(std::uint64_t sequence) {
  SensorEvent event;
  event.lidar.sequence = sequence;
  event.lidar.points.resize(3);
  return event;
}

SensorTime At(double s) { return SensorTimeFromSeconds(s); }

TEST(OdometryWaitBufferTest, ReleasesFramesInOrderOnceTheOdometryCoversThem) {
  OdometryWaitBuffer buffer(4, milliseconds(200));
  const Clock::time_point t0 = Clock::now();
  for (std::uint64_t i = 0; i < 3; ++i) {
    SensorEvent event = Frame(i);
    buffer.Push(&event, At(10.1 + 0.1 * static_cast<double>(i)), t0);
  }
  SensorTime odometry_until = At(10.05);
  const auto covers = [&](SensorTime stamp) { return stamp <= odometry_until; };
  SensorEvent out;
  EXPECT_FALSE(buffer.PopReady(covers, t0, &out));
  odometry_until = At(10.25);  // covers frames 0 and 1, not 2
  ASSERT_TRUE(buffer.PopReady(covers, t0, &out));
  EXPECT_EQ(out.lidar.sequence, 0u);
  EXPECT_EQ(out.lidar.points.size(), 3u);
  ASSERT_TRUE(buffer.PopReady(covers, t0, &out));
  EXPECT_EQ(out.lidar.sequence, 1u);
  EXPECT_FALSE(buffer.PopReady(covers, t0, &out));
  EXPECT_EQ(buffer.size(), 1u);
  EXPECT_EQ(buffer.stats().released_covered, 2u);
}

TEST(OdometryWaitBufferTest, AFrameUncoveredForMaxWaitIsReleasedAndCounted) {
  OdometryWaitBuffer buffer(4, milliseconds(200));
  const Clock::time_point t0 = Clock::now();
  SensorEvent event = Frame(7);
  buffer.Push(&event, At(1.0), t0);
  const auto never = [](SensorTime) { return false; };
  SensorEvent out;
  EXPECT_FALSE(buffer.PopReady(never, t0 + milliseconds(199), &out));
  ASSERT_TRUE(buffer.PopReady(never, t0 + milliseconds(200), &out));
  EXPECT_EQ(out.lidar.sequence, 7u);
  EXPECT_EQ(buffer.stats().released_timeout, 1u);
  EXPECT_TRUE(buffer.empty());
}

TEST(OdometryWaitBufferTest, AFullBufferReleasesItsOldestFrame) {
  OdometryWaitBuffer buffer(2, milliseconds(200));
  const Clock::time_point t0 = Clock::now();
  for (std::uint64_t i = 0; i < 2; ++i) {
    SensorEvent event = Frame(i);
    buffer.Push(&event, At(static_cast<double>(i)), t0);
  }
  EXPECT_TRUE(buffer.full());
  const auto never = [](SensorTime) { return false; };
  SensorEvent out;
  ASSERT_TRUE(buffer.PopReady(never, t0, &out));
  EXPECT_EQ(out.lidar.sequence, 0u);
  EXPECT_FALSE(buffer.PopReady(never, t0, &out));  // no longer full
  EXPECT_EQ(buffer.stats().released_overflow, 1u);
  ASSERT_TRUE(buffer.Flush(&out));
  EXPECT_EQ(out.lidar.sequence, 1u);
  EXPECT_FALSE(buffer.Flush(&out));
  EXPECT_EQ(buffer.stats().released_flush, 1u);
  EXPECT_EQ(buffer.stats().frames, 2u);
}

}  // namespace
}  // namespace wsdf::runtime
