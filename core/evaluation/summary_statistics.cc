#include "core/evaluation/summary_statistics.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wsdf {

SummaryStatistics Summarize(std::span<const double> values) {
  SummaryStatistics summary;
  summary.count = values.size();
  if (values.empty()) return summary;
  const double n = static_cast<double>(values.size());
  double sum = 0.0, sum_of_squares = 0.0;
  for (const double value : values) {
    sum += value;
    sum_of_squares += value * value;
  }
  summary.mean = sum / n;
  double squared_deviations = 0.0;  // Two-pass for accuracy.
  for (const double value : values) squared_deviations += (value - summary.mean) * (value - summary.mean);
  summary.std_dev = std::sqrt(squared_deviations / n);
  summary.rmse = std::sqrt(sum_of_squares / n);

  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t middle = sorted.size() / 2;
  summary.median = sorted.size() % 2 == 1 ? sorted[middle] : 0.5 * (sorted[middle - 1] + sorted[middle]);
  summary.min = sorted.front();
  summary.max = sorted.back();
  return summary;
}

}  // namespace wsdf
