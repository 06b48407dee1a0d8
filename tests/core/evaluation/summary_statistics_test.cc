#include "core/evaluation/summary_statistics.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(SummaryStatisticsTest, SummarisesAnEvenSample) {
  const std::vector<double> values = {4.0, 1.0, 3.0, 2.0};
  const SummaryStatistics summary = Summarize(values);
  EXPECT_EQ(summary.count, 4u);
  EXPECT_DOUBLE_EQ(summary.mean, 2.5);
  EXPECT_DOUBLE_EQ(summary.std_dev, std::sqrt(1.25));  // Population standard deviation.
  EXPECT_DOUBLE_EQ(summary.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(summary.median, 2.5);
  EXPECT_DOUBLE_EQ(summary.min, 1.0);
  EXPECT_DOUBLE_EQ(summary.max, 4.0);
}

TEST(SummaryStatisticsTest, MedianOfAnOddSampleIsTheMiddleValue) {
  const std::vector<double> values = {9.0, 0.5, 2.0};
  EXPECT_DOUBLE_EQ(Summarize(values).median, 2.0);
}

TEST(SummaryStatisticsTest, EmptySampleIsAllZero) {
  const SummaryStatistics summary = Summarize({});
  EXPECT_EQ(summary.count, 0u);
  EXPECT_EQ(summary.mean, 0.0);
  EXPECT_EQ(summary.std_dev, 0.0);
  EXPECT_EQ(summary.max, 0.0);
}

}  // namespace
}  // namespace wsdf
