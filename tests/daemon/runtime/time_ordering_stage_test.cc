#include "daemon/runtime/time_ordering_stage.h"

#include <gtest/gtest.h>

namespace wsdf::runtime {
namespace {

SensorTime At(std::int64_t ms) { return SensorTime(std::chrono::milliseconds(ms)); }

TEST(TimeOrderingStageTest, DropsAndCountsOutOfOrderAndDuplicateStamps) {
  TimeOrderingStage stage;
  EXPECT_TRUE(stage.Accept(At(100)));
  EXPECT_TRUE(stage.Accept(At(200)));
  EXPECT_FALSE(stage.Accept(At(200)));  // duplicate
  EXPECT_FALSE(stage.Accept(At(150)));  // out of order
  EXPECT_TRUE(stage.Accept(At(201)));
  EXPECT_FALSE(stage.Accept(At(100)));
  EXPECT_EQ(stage.stats().accepted, 3u);
  EXPECT_EQ(stage.stats().duplicates, 1u);
  EXPECT_EQ(stage.stats().out_of_order, 2u);
  EXPECT_EQ(stage.newest(), At(201));
}

TEST(TimeOrderingStageTest, AcceptsAnyFirstStamp) {
  TimeOrderingStage stage;
  EXPECT_FALSE(stage.newest());
  EXPECT_TRUE(stage.Accept(At(-5)));
}

TEST(TimeOrderingStageTest, EqualStampsCanBeAccepted) {
  TimeOrderingStage stage(TimeOrderingStage::EqualStamps::kAccept);
  const SensorTime t = SensorTimeFromSeconds(10.0);
  EXPECT_TRUE(stage.Accept(t));
  EXPECT_TRUE(stage.Accept(t));  // a wheel frame logged in the same tick as an IMU frame
  EXPECT_FALSE(stage.Accept(SensorTimeFromSeconds(9.0)));
  EXPECT_EQ(stage.stats().accepted, 2U);
  EXPECT_EQ(stage.stats().duplicates, 0U);
  EXPECT_EQ(stage.stats().out_of_order, 1U);
}

}  // namespace
}  // namespace wsdf::runtime
