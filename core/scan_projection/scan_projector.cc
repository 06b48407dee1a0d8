#include "core/scan_projection/scan_projector.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace wsdf {
namespace {

bool IsFinite(const TimedPoint3d& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.z_m);
}

SensorTime ReferenceTime(std::span<const TimedPoint3d> points, SensorTime frame_stamp) {
  double last_s = 0.0;
  for (const TimedPoint3d& p : points) {
    if (std::isfinite(p.time_offset_s)) last_s = std::max(last_s, double{p.time_offset_s});
  }
  return frame_stamp + SensorDuration(std::llround(last_s * 1e9));
}

}  // namespace

ScanProjector::ScanProjector(const ScanProjectionOptions& options) : options_(options) {
  assert(options_.Validate().empty());
  for (const std::uint16_t ring : options_.rings) ring_mask_ |= std::uint64_t{1} << ring;
  const Eigen::Isometry3d T = options_.mount.T_base_sensor();
  R_base_sensor_ = T.linear().cast<float>();
  t_base_sensor_m_ = T.translation().cast<float>();
}

bool ScanProjector::Selected(const TimedPoint3d& p, ScanProjectionStats* stats) const {
  if (!IsFinite(p)) {
    ++stats->non_finite;
    return false;
  }
  if (options_.mode == ProjectionMode::kRingSelection &&
      (p.ring >= 64 || (ring_mask_ & (std::uint64_t{1} << p.ring)) == 0)) {
    ++stats->dropped_by_ring;
    return false;
  }
  return true;
}

void ScanProjector::SelectAndTransform(std::span<const TimedPoint3d> points_sensor,
                                       std::vector<TimedPoint3d>* out, ScanProjectionStats* stats) const {
  out->reserve(points_sensor.size());
  const bool band = options_.mode == ProjectionMode::kHeightBand;
  const auto z_min = static_cast<float>(options_.z_min_m), z_max = static_cast<float>(options_.z_max_m);
  for (const TimedPoint3d& p : points_sensor) {
    if (!Selected(p, stats)) continue;
    const Eigen::Vector3f q = R_base_sensor_ * Eigen::Vector3f(p.x_m, p.y_m, p.z_m) + t_base_sensor_m_;
    // The planar de-skew keeps z, so the band can be applied before it.
    if (band && !(q.z() >= z_min && q.z() <= z_max)) {
      ++stats->dropped_by_band;
      continue;
    }
    out->push_back(TimedPoint3d{q.x(), q.y(), q.z(), p.ring, p.time_offset_s});
  }
}

void ScanProjector::Bin(const std::vector<TimedPoint3d>& points_base, LaserScan* scan,
                        ScanProjectionStats* stats) const {
  const auto min_range = static_cast<float>(options_.min_range_m);
  const auto max_range = static_cast<float>(options_.max_range_m);
  const double bins_per_rad = static_cast<double>(options_.beams) / (2.0 * std::numbers::pi);
  const auto beams = static_cast<std::int64_t>(options_.beams);
  for (const TimedPoint3d& p : points_base) {
    const float range_m = std::hypot(p.x_m, p.y_m);
    if (!(range_m >= min_range && range_m < max_range)) {
      ++stats->dropped_by_range;
      continue;
    }
    const double angle_rad = std::atan2(double{p.y_m}, double{p.x_m}) + std::numbers::pi;
    const std::int64_t bin = std::llround(angle_rad * bins_per_rad) % beams;
    float& slot = scan->ranges_m[static_cast<std::size_t>(bin)];
    slot = std::min(slot, range_m);
    ++stats->binned;
  }
  for (const float r : scan->ranges_m) stats->bins_filled += r < max_range ? 1 : 0;
}

LaserScan ScanProjector::Project(std::span<const TimedPoint3d> points_sensor, SensorTime frame_stamp,
                                 const MotionModel* T_odom_base_at, ScanProjectionStats* stats) const {
  ScanProjectionStats local;
  ScanProjectionStats* s = stats != nullptr ? stats : &local;
  *s = ScanProjectionStats{};
  s->points_in = points_sensor.size();
  LaserScan scan;
  scan.stamp = ReferenceTime(points_sensor, frame_stamp);
  scan.angle_min_rad = -std::numbers::pi;
  scan.angle_increment_rad = 2.0 * std::numbers::pi / static_cast<double>(options_.beams);
  scan.range_max_m = options_.max_range_m;
  scan.ranges_m.assign(options_.beams, static_cast<float>(options_.max_range_m));

  std::vector<TimedPoint3d> points_base;
  SelectAndTransform(points_sensor, &points_base, s);
  if (T_odom_base_at != nullptr && *T_odom_base_at) {
    const DeskewStats d =
        DeskewPoints(&points_base, frame_stamp, scan.stamp, *T_odom_base_at, options_.deskew);
    s->deskewed = d.deskewed;
    s->without_pose_kept = d.without_pose_kept;
    s->dropped_without_pose = d.without_pose_dropped;
    s->reference_pose_missing = d.reference_pose_missing;
  }
  Bin(points_base, &scan, s);
  return scan;
}

}  // namespace wsdf
