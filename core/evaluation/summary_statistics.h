#pragma once

#include <cstddef>
#include <span>

namespace wsdf {

/// Summary of a sample of non-negative errors. Standard deviation is the population one (divide by N),
/// as in the relations-metric tables. All zero for an empty sample. Value type.
struct SummaryStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  double std_dev = 0.0;  ///< Population standard deviation.
  double rmse = 0.0;     ///< sqrt(mean of squares).
  double median = 0.0;   ///< Mean of the two middle values for an even count.
  double min = 0.0;
  double max = 0.0;
};

/// Computes the summary of `values` (which need not be sorted). Pure function.
SummaryStatistics Summarize(std::span<const double> values);

}  // namespace wsdf
