#include "core/front_end/scan_filter.h"

#include <cmath>

namespace wsdf {

std::string ScanFilterOptions::Validate() const {
  if (!(min_range_m >= 0.0)) return "scan_filter.min_range_m must be >= 0";
  if (!(max_range_m > min_range_m)) return "scan_filter.max_range_m must be > min_range_m";
  return {};
}

FilteredScan FilterScan(const LaserScan& scan, const ScanFilterOptions& options) {
  FilteredScan out;
  out.stats.beams = scan.ranges_m.size();
  out.points_sensor.reserve(scan.ranges_m.size());
  out.ranges_m.reserve(scan.ranges_m.size());
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double range_m = scan.ranges_m[i];
    if (!std::isfinite(range_m)) {
      ++out.stats.non_finite;
    } else if (range_m < 0.0) {
      ++out.stats.negative;
    } else if (range_m < options.min_range_m) {
      ++out.stats.too_short;
    } else if (scan.range_max_m > 0.0 && range_m >= scan.range_max_m) {
      ++out.stats.no_return;
    } else if (range_m > options.max_range_m) {
      ++out.stats.too_long;
    } else {
      const double angle_rad = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
      out.points_sensor.emplace_back(range_m * std::cos(angle_rad), range_m * std::sin(angle_rad));
      out.ranges_m.push_back(range_m);
    }
  }
  out.stats.kept = out.points_sensor.size();
  return out;
}

}  // namespace wsdf
