#include "tools/synth/ring_return_model.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace wsdf::synth {

std::string RingReturnModelOptions::Validate() const {
  if (!(mount_height_m > 0.0 && mount_height_m < 10.0)) return "mount height must be in (0, 10) m";
  if (!(ceiling_height_m > mount_height_m && ceiling_height_m < 100.0)) {
    return "ceiling height must be above the mount height and below 100 m";
  }
  if (!(lens_offset_m >= 0.0 && lens_offset_m < 0.2)) return "lens offset must be in [0, 0.2) m";
  return {};
}

RingReturnModel::RingReturnModel(const RingReturnModelOptions& options) : options_(options) {
  assert(options_.Validate().empty());
}

RingReturn RingReturnModel::Along(double horizontal_m, double elevation_rad, Surface surface) const {
  const double distance_m = (horizontal_m - options_.lens_offset_m) / std::cos(elevation_rad);
  if (!(distance_m > 0.0) || !std::isfinite(distance_m)) return {};
  return {distance_m, surface};
}

RingReturn RingReturnModel::Return(double elevation_deg, bool scan_laser,
                                   std::optional<double> wall_range_m) const {
  const double elevation_rad = elevation_deg * std::numbers::pi / 180.0;
  if (scan_laser) return wall_range_m ? Along(*wall_range_m, elevation_rad, Surface::kWall) : RingReturn{};
  if (elevation_rad == 0.0) return wall_range_m ? Along(*wall_range_m, 0.0, Surface::kWall) : RingReturn{};
  const bool down = elevation_rad < 0.0;
  const double rise_m = down ? options_.mount_height_m : options_.ceiling_height_m - options_.mount_height_m;
  const double plane_horizontal_m = rise_m / std::tan(std::abs(elevation_rad));
  if (wall_range_m && *wall_range_m < plane_horizontal_m)
    return Along(*wall_range_m, elevation_rad, Surface::kWall);
  return Along(plane_horizontal_m, elevation_rad, down ? Surface::kFloor : Surface::kCeiling);
}

}  // namespace wsdf::synth
