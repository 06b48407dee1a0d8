#include "daemon/runtime/sensor_to_scan.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <span>
#include <variant>

namespace wsdf::runtime {
namespace {

/// The span before the newest odometry pose over which its velocity is taken for extrapolation, seconds.
constexpr double kVelocityWindowS = 0.02;

}  // namespace

SensorToScan::SensorToScan(const SensorToScanOptions& options, const CanConfig* can)
    : options_(options), projector_(options.projection) {
  assert(options_.Validate().empty());
  if (can != nullptr) {
    assert(can->Validate().empty());
    decoder_.emplace(can->map);
    wheels_.emplace(can->wheel_odometry);
    integrator_.emplace(can->integrator);
    motion_model_ = [this](SensorTime stamp) { return OdometryAt(stamp); };
  }
}

void SensorToScan::AddCanFrame(const can::CanFrame& frame) {
  ++stats_.can_frames;
  if (!decoder_) return;
  const can::CanMeasurement measurement = decoder_->Decode(frame);
  if (const auto* imu = std::get_if<odometry::ImuMeasurement>(&measurement)) {
    ++stats_.imu_samples;
    integrator_->AddImu(*imu);
  } else if (const auto* wheel = std::get_if<odometry::WheelOdometryMeasurement>(&measurement)) {
    if (const std::optional<odometry::BodyVelocity> velocity = wheels_->Update(*wheel)) {
      ++stats_.wheel_samples;
      integrator_->AddWheelVelocity(wheel->stamp, *velocity);
    }
  }
}

std::optional<Pose2D> SensorToScan::OdometryAt(SensorTime stamp) {
  if (!integrator_) return std::nullopt;
  if (std::optional<Pose2D> pose = integrator_->PoseAt(stamp)) return pose;
  const std::optional<odometry::TimedPose> latest = integrator_->Latest();
  if (!latest || stamp < latest->stamp) return std::nullopt;
  const double ahead_s = ToSeconds(stamp - latest->stamp);
  if (ahead_s > options_.max_extrapolation_s) return std::nullopt;
  const SensorTime window_start =
      latest->stamp - SensorDuration(static_cast<std::int64_t>(kVelocityWindowS * 1e9));
  const std::optional<Pose2D> increment = integrator_->Increment(window_start, latest->stamp);
  ++stats_.extrapolated_poses;
  if (!increment) return latest->pose;  // One sample only: no velocity yet.
  const double f = ahead_s / kVelocityWindowS;
  return latest->pose * Pose2D(f * increment->x(), f * increment->y(), f * increment->yaw());
}

bool SensorToScan::OdometryCovers(SensorTime stamp) const {
  if (!integrator_) return false;
  const std::optional<odometry::TimedPose> latest = integrator_->Latest();
  const SensorDuration slack(std::llround(options_.odometry_slack_s * 1e9));
  return latest && latest->stamp + slack >= stamp;
}

SensorTime SensorToScan::OdometryNeededUntil(const LidarFrame& frame) const {
  double last_s = 0.0;  // As ScanProjector's reference time.
  for (const LidarPoint& p : frame.points) {
    if (std::isfinite(p.time_offset_s)) last_s = std::max(last_s, double{p.time_offset_s});
  }
  last_s += options_.projection.deskew.pose_sample_interval_s;
  return frame.stamp + SensorDuration(std::llround(last_s * 1e9));
}

bool SensorToScan::AddLidarFrame(const LidarFrame& frame, ProjectedScan* out) {
  ++stats_.frames;
  ToTimedPoints(std::span<const LidarPoint>(frame.points), &points_);
  out->projection = ScanProjectionStats{};
  out->scan =
      projector_.Project(points_, frame.stamp, integrator_ ? &motion_model_ : nullptr, &out->projection);
  if (out->projection.binned < options_.min_binned_points) {
    ++stats_.sparse_frames;
    return false;
  }
  ++stats_.scans;
  out->frame_sequence = frame.sequence;
  out->T_odom_base = OdometryAt(out->scan.stamp);
  if (out->projection.deskewed > 0) ++stats_.deskewed_scans;
  if (!out->T_odom_base) ++stats_.scans_without_odometry;
  stats_.points_without_pose += out->projection.without_pose_kept;
  return true;
}

}  // namespace wsdf::runtime
