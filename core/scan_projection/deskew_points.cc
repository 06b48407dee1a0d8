#include "core/scan_projection/deskew_points.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace wsdf {
namespace {

/// T_ref_point as plain numbers, interpolated linearly between samples (rotation as cos/sin pairs).
struct PlanarTransform {
  double cos_yaw = 1.0, sin_yaw = 0.0, x_m = 0.0, y_m = 0.0;
};

PlanarTransform ToPlanar(const Pose2D& T) { return {std::cos(T.yaw()), std::sin(T.yaw()), T.x(), T.y()}; }

PlanarTransform Lerp(const PlanarTransform& a, const PlanarTransform& b, double f) {
  return {a.cos_yaw + f * (b.cos_yaw - a.cos_yaw), a.sin_yaw + f * (b.sin_yaw - a.sin_yaw),
          a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)};
}

SensorTime TimeAt(SensorTime frame_stamp, double offset_s) {
  return frame_stamp + SensorDuration(std::llround(offset_s * 1e9));
}

/// Samples of T_ref_base every step_s over [first_s, last_s] after the frame stamp; none if step_s is 0.
class MotionSamples {
 public:
  MotionSamples(const MotionModel& model, const Pose2D& T_odom_ref, SensorTime frame_stamp, double first_s,
                double last_s, double step_s)
      : first_s_(first_s), step_s_(step_s) {
    if (step_s <= 0.0) return;
    const auto count = static_cast<std::size_t>(std::ceil((last_s - first_s) / step_s)) + 1;
    const Pose2D T_ref_odom = T_odom_ref.inverse();
    samples_.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      const auto pose = model(TimeAt(frame_stamp, first_s + static_cast<double>(k) * step_s));
      samples_.push_back(pose ? std::optional(ToPlanar(T_ref_odom * *pose)) : std::nullopt);
    }
  }

  /// Precondition: constructed with step_s > 0 and t_s within [first_s, last_s].
  std::optional<PlanarTransform> At(double t_s) const {
    const double u = std::max(0.0, (t_s - first_s_) / step_s_);
    const auto k = std::min(static_cast<std::size_t>(u), samples_.size() - 1);
    const std::size_t k1 = std::min(k + 1, samples_.size() - 1);
    if (!samples_[k] || !samples_[k1]) return std::nullopt;
    return Lerp(*samples_[k], *samples_[k1], std::clamp(u - static_cast<double>(k), 0.0, 1.0));
  }

 private:
  double first_s_;
  double step_s_;
  std::vector<std::optional<PlanarTransform>> samples_;
};

void Apply(const PlanarTransform& T, TimedPoint3d* p) {
  const double x = p->x_m, y = p->y_m;
  p->x_m = static_cast<float>(T.cos_yaw * x - T.sin_yaw * y + T.x_m);
  p->y_m = static_cast<float>(T.sin_yaw * x + T.cos_yaw * y + T.y_m);
}

bool ValidTime(const TimedPoint3d& p) { return std::isfinite(p.time_offset_s) && p.time_offset_s >= 0.0f; }

}  // namespace

std::string DeskewOptions::Validate() const {
  if (!(pose_sample_interval_s >= 0.0 && pose_sample_interval_s <= 0.1)) {
    return "pose_sample_interval_s must be in [0, 0.1]";
  }
  return {};
}

DeskewStats DeskewPoints(std::vector<TimedPoint3d>* points_base, SensorTime frame_stamp,
                         SensorTime reference_time, const MotionModel& T_odom_base_at,
                         const DeskewOptions& options) {
  assert(options.Validate().empty());
  DeskewStats stats;
  stats.points_in = points_base->size();
  const auto T_odom_ref = T_odom_base_at(reference_time);
  stats.reference_pose_missing = !T_odom_ref.has_value();
  double first_s = 0.0, last_s = 0.0;
  bool any_time = false;
  for (const TimedPoint3d& p : *points_base) {
    if (!ValidTime(p)) continue;
    first_s = any_time ? std::min(first_s, double{p.time_offset_s}) : double{p.time_offset_s};
    last_s = any_time ? std::max(last_s, double{p.time_offset_s}) : double{p.time_offset_s};
    any_time = true;
  }
  const bool sampled = options.pose_sample_interval_s > 0.0 && T_odom_ref && any_time;
  const MotionSamples samples(T_odom_base_at, T_odom_ref.value_or(Pose2D()), frame_stamp, first_s, last_s,
                              sampled ? options.pose_sample_interval_s : 0.0);
  const Pose2D T_ref_odom = T_odom_ref.value_or(Pose2D()).inverse();
  std::size_t kept = 0;
  for (TimedPoint3d& p : *points_base) {
    const bool valid_time = ValidTime(p);
    if (!valid_time) ++stats.non_finite_time;
    std::optional<PlanarTransform> T_ref_point;
    if (valid_time && T_odom_ref) {
      if (sampled) {
        T_ref_point = samples.At(double{p.time_offset_s});
      } else if (const auto pose = T_odom_base_at(TimeAt(frame_stamp, double{p.time_offset_s}))) {
        T_ref_point = ToPlanar(T_ref_odom * *pose);
      }
    }
    if (T_ref_point) {
      Apply(*T_ref_point, &p);
      ++stats.deskewed;
    } else if (options.drop_points_without_pose) {
      ++stats.without_pose_dropped;
      continue;
    } else {
      ++stats.without_pose_kept;
    }
    (*points_base)[kept++] = p;
  }
  points_base->resize(kept);
  return stats;
}

}  // namespace wsdf
