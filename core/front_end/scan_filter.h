#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/laser_scan.h"

namespace wsdf {

struct ScanFilterOptions {
  /// Readings shorter than this are dropped (the robot's own body, dust on the window), metres.
  double min_range_m = 0.1;
  /// Readings longer than this are dropped as unreliable for mapping, metres (the sensor's own
  /// "no return" value, LaserScan::range_max_m, is always dropped).
  double max_range_m = 40.0;

  /// Empty when valid, else what is wrong.
  std::string Validate() const;
};

/// What the filter kept and why it dropped the rest.
struct ScanFilterStats {
  std::size_t beams = 0;
  std::size_t kept = 0;
  std::size_t non_finite = 0;  ///< NaN or ±inf readings.
  std::size_t negative = 0;    ///< Readings below zero.
  std::size_t too_short = 0;   ///< In [0, min_range_m).
  std::size_t no_return = 0;   ///< At or above the sensor's own range_max_m.
  std::size_t too_long = 0;    ///< Above max_range_m (but a real return).
};

/// The valid beams of one scan as points in the sensor frame, with their ranges.
struct FilteredScan {
  std::vector<Eigen::Vector2d> points_sensor;
  std::vector<double> ranges_m;
  ScanFilterStats stats;
};

/// Turns a LaserScan into points, dropping (and counting) every invalid reading. Pure function.
FilteredScan FilterScan(const LaserScan& scan, const ScanFilterOptions& options);

}  // namespace wsdf
