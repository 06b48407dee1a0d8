#include "core/map/wsdf_cell.h"

#include <gtest/gtest.h>

namespace wsdf {
namespace {

WsdfWeightOptions Options() {
  WsdfWeightOptions o;
  o.min_distance_m = 1.0;
  o.max_distance_m = 10.0;
  o.max_weight = 2.0;
  o.skip_ratio = 0.25;
  o.max_accumulated_weight = 5.0;
  return o;
}

TEST(WsdfUpdateWeight, FollowsEquationOneBetweenTheLimits) {
  const WsdfWeightOptions o = Options();
  const double d = 3.0;
  const double expected = (1.0 / (d * d) - 1.0 / 100.0) / (1.0 - 1.0 / 100.0) * 2.0;
  EXPECT_NEAR(WsdfUpdateWeight(d, o), expected, 1e-12);
}

TEST(WsdfUpdateWeight, IsClampedToMaxWeightAndZero) {
  const WsdfWeightOptions o = Options();
  EXPECT_DOUBLE_EQ(WsdfUpdateWeight(1.0, o), 2.0);
  EXPECT_DOUBLE_EQ(WsdfUpdateWeight(0.2, o), 2.0);
  EXPECT_NEAR(WsdfUpdateWeight(10.0, o), 0.0, 1e-15);
  EXPECT_NEAR(WsdfUpdateWeight(50.0, o), 0.0, 1e-15);
}

TEST(WsdfUpdateWeight, DecreasesWithRange) {
  const WsdfWeightOptions o = Options();
  double previous = WsdfUpdateWeight(1.0, o);
  for (double d = 1.5; d <= 10.0; d += 0.5) {
    const double w = WsdfUpdateWeight(d, o);
    EXPECT_LT(w, previous) << d;
    previous = w;
  }
}

TEST(WsdfCell, MergeIsTheWeightedRunningMean) {
  const WsdfWeightOptions o = Options();
  WsdfCell cell;
  EXPECT_FALSE(cell.known());
  ASSERT_TRUE(cell.Merge(0.10, 1.0, o));
  EXPECT_FLOAT_EQ(cell.distance_m, 0.10f);
  EXPECT_FLOAT_EQ(cell.weight, 1.0f);
  ASSERT_TRUE(cell.Merge(0.40, 0.5, o));
  EXPECT_NEAR(cell.distance_m, (1.0 * 0.10 + 0.5 * 0.40) / 1.5, 1e-6);
  EXPECT_FLOAT_EQ(cell.weight, 1.5f);
  EXPECT_FLOAT_EQ(cell.max_update_weight, 1.0f);
}

TEST(WsdfCell, SkipsUpdatesBelowRatioOfLargestWeight) {
  const WsdfWeightOptions o = Options();  // r = 25 %
  WsdfCell cell;
  ASSERT_TRUE(cell.Merge(0.0, 2.0, o));
  EXPECT_FALSE(cell.Merge(1.0, 0.49, o));  // below 0.25 · 2.0
  EXPECT_FLOAT_EQ(cell.distance_m, 0.0f);
  EXPECT_FLOAT_EQ(cell.weight, 2.0f);
  EXPECT_TRUE(cell.Merge(1.0, 0.5, o));  // exactly r%·w_last_max is kept
  EXPECT_FALSE(cell.Merge(1.0, 0.0, o));
}

TEST(WsdfCell, AccumulatedWeightIsCapped) {
  const WsdfWeightOptions o = Options();  // cap 5 · W_max = 10
  WsdfCell cell;
  for (int i = 0; i < 20; ++i) cell.Merge(0.0, 2.0, o);
  EXPECT_FLOAT_EQ(cell.weight, 10.0f);
  // With the cap, a new observation still moves the mean by w / (W_cap + w).
  cell.Merge(1.2, 2.0, o);
  EXPECT_NEAR(cell.distance_m, 1.2 * 2.0 / 12.0, 1e-6);
}

}  // namespace
}  // namespace wsdf
