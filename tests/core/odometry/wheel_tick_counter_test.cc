#include "core/odometry/wheel_tick_counter.h"

#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

namespace wsdf::odometry {
namespace {

TEST(WheelTickCounterTest, FirstReadingGivesNoDistance) {
  WheelTickCounter counter(WheelTickCounterOptions{.counter_bits = 16, .ticks_per_m = 100.0});
  EXPECT_FALSE(counter.Update(1234).has_value());
  EXPECT_DOUBLE_EQ(*counter.Update(1334), 1.0);
}

TEST(WheelTickCounterTest, ForwardWrapAroundOf16BitCounter) {
  WheelTickCounter counter(WheelTickCounterOptions{.counter_bits = 16, .ticks_per_m = 10.0});
  counter.Update(65530);
  // 65530 -> 65535 -> 0 -> 4: 10 ticks forward.
  EXPECT_DOUBLE_EQ(*counter.Update(4), 1.0);
  EXPECT_EQ(counter.stats().wraps_forward, 1u);
}

TEST(WheelTickCounterTest, BackwardWrapAroundOf16BitCounter) {
  WheelTickCounter counter(WheelTickCounterOptions{.counter_bits = 16, .ticks_per_m = 10.0});
  counter.Update(3);
  EXPECT_DOUBLE_EQ(*counter.Update(65533), -0.6);  // 3 -> 65533 is 6 ticks backward.
  EXPECT_EQ(counter.stats().wraps_backward, 1u);
}

TEST(WheelTickCounterTest, SignedStepHandlesAllWidths) {
  EXPECT_EQ(WheelTickCounter::SignedStep(250, 4, 8), 10);
  EXPECT_EQ(WheelTickCounter::SignedStep(4, 250, 8), -10);
  EXPECT_EQ(WheelTickCounter::SignedStep(0, 127, 8), 127);
  EXPECT_EQ(WheelTickCounter::SignedStep(0, 128, 8), -128);
  EXPECT_EQ(WheelTickCounter::SignedStep(0xFFFFFFFFu, 1, 32), 2);
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(WheelTickCounter::SignedStep(max, 0, 64), 1);
  EXPECT_EQ(WheelTickCounter::SignedStep(0, max, 64), -1);
}

TEST(WheelTickCounterTest, RejectsReadingBeyondCounterWidth) {
  WheelTickCounter counter(WheelTickCounterOptions{.counter_bits = 12, .ticks_per_m = 1.0});
  counter.Update(10);
  EXPECT_FALSE(counter.Update(4096).has_value());
  EXPECT_EQ(counter.stats().out_of_range, 1u);
  EXPECT_DOUBLE_EQ(*counter.Update(20), 10.0);  // The bad reading did not replace the previous one.
}

TEST(WheelTickCounterTest, NegativeTicksPerMetreFlipsDirection) {
  WheelTickCounter counter(WheelTickCounterOptions{.counter_bits = 16, .ticks_per_m = -50.0});
  counter.Update(100);
  EXPECT_DOUBLE_EQ(*counter.Update(150), -1.0);
}

TEST(WheelTickCounterTest, ResetStartsAgain) {
  WheelTickCounter counter(WheelTickCounterOptions{});
  counter.Update(100);
  counter.Reset();
  EXPECT_FALSE(counter.Update(5000).has_value());
}

TEST(WheelTickCounterTest, ValidateRejectsBadOptions) {
  EXPECT_TRUE(WheelTickCounterOptions{}.Validate().empty());
  EXPECT_FALSE((WheelTickCounterOptions{.counter_bits = 0}).Validate().empty());
  EXPECT_FALSE((WheelTickCounterOptions{.counter_bits = 65}).Validate().empty());
  EXPECT_FALSE((WheelTickCounterOptions{.counter_bits = 16, .ticks_per_m = 0.0}).Validate().empty());
}

}  // namespace
}  // namespace wsdf::odometry
