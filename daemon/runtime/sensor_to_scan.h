#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "core/odometry/odometry_integrator.h"
#include "core/odometry/wheel_odometry_model.h"
#include "core/scan_projection/scan_projection_options.h"
#include "core/scan_projection/scan_projector.h"
#include "core/scan_projection/timed_point3d.h"
#include "daemon/config/can_config.h"
#include "daemon/runtime/sensor_to_scan_options.h"
#include "drivers/can/can_frame.h"
#include "drivers/can/can_message_decoder.h"
#include "drivers/robosense/lidar_frame.h"

namespace wsdf::runtime {

/// One planar scan made from one LiDAR frame: in the BASE frame (x forward, y left), stamped at the frame's
/// last point, with the odometry pose at that stamp when CAN odometry covers it.
struct ProjectedScan {
  LaserScan scan;
  std::optional<Pose2D> T_odom_base;  ///< At scan.stamp; nullopt without (usable) odometry.
  std::uint64_t frame_sequence = 0;   ///< LidarFrame::sequence.
  ScanProjectionStats projection;     ///< This frame's projection counters.
};

/// Counters of SensorToScan. Every frame is counted in exactly one of scans, sparse_frames.
struct SensorToScanStats {
  std::uint64_t frames = 0;          ///< LiDAR frames given.
  std::uint64_t scans = 0;           ///< Scans produced.
  std::uint64_t sparse_frames = 0;   ///< Frames with fewer than min_binned_points binned points, dropped.
  std::uint64_t deskewed_scans = 0;  ///< Scans whose points were motion-compensated.
  std::uint64_t scans_without_odometry = 0;  ///< Scans without an odometry pose at their stamp.
  std::uint64_t extrapolated_poses = 0;      ///< Odometry queries answered by extrapolation.
  std::uint64_t can_frames = 0;              ///< CAN frames given.
  std::uint64_t imu_samples = 0;             ///< IMU measurements decoded and given to the integrator.
  std::uint64_t wheel_samples = 0;           ///< Wheel velocities given to the integrator.
  std::uint64_t points_without_pose = 0;     ///< Points kept as measured for lack of a pose (sum).
};

/// The sensor-to-scan stage shared by the daemon's pipeline and wsdf-offline's pcap input: CAN frames are
/// decoded through the message map into IMU and wheel measurements and integrated into odometry
/// (T_odom_base); each RoboSense frame is projected into a planar LaserScan in the base frame, de-skewed
/// with that odometry, and paired with the odometry pose at the scan's stamp. Without a CAN configuration
/// it projects without de-skew and gives no odometry (LiDAR-only). Both inputs must use the same clock
/// (the driver's host time source and the CAN kernel stamps are both CLOCK_REALTIME). No threads, no I/O;
/// buffers are reused across frames. Not thread-safe: one thread feeds it.
class SensorToScan {
 public:
  /// `options` must be valid (asserted); `can` may be null (LiDAR-only), else valid.
  SensorToScan(const SensorToScanOptions& options, const CanConfig* can);

  /// Decodes one CAN frame and feeds the odometry. Unknown or malformed frames are counted by the decoder.
  void AddCanFrame(const can::CanFrame& frame);

  /// Projects one LiDAR frame into `*out`. False (and `*out` unspecified) for a frame too sparse to use.
  bool AddLidarFrame(const LidarFrame& frame, ProjectedScan* out);

  /// T_odom_base at `stamp` (interpolated, or extrapolated up to max_extrapolation_s past the newest
  /// odometry); nullopt without odometry there.
  std::optional<Pose2D> OdometryAt(SensorTime stamp);

  /// True when the odometry reaches `stamp` up to options.odometry_slack_s (a wheel sample at or after
  /// `stamp` - slack was integrated): poses up to `stamp` are interpolated or extrapolated at most the slack,
  /// and with slack 0 no longer change with later CAN frames. Always false without a CAN configuration. The
  /// daemon and wsdf-offline project a frame only once this holds for OdometryNeededUntil(frame) (or the CAN
  /// input is given up on), so that both make the same scan from it whatever the order in which the two
  /// streams arrived.
  bool OdometryCovers(SensorTime stamp) const;

  /// The latest time at which projecting `frame` queries the odometry: its last point (the scan's stamp)
  /// plus one de-skew pose sample interval (the samples may reach that far past it).
  SensorTime OdometryNeededUntil(const LidarFrame& frame) const;

  bool has_odometry_input() const { return decoder_.has_value(); }
  const SensorToScanStats& stats() const { return stats_; }
  /// Decoder counters; nullptr without a CAN configuration.
  const can::CanDecoderStats* decoder_stats() const { return decoder_ ? &decoder_->stats() : nullptr; }
  /// Integrator counters; nullptr without a CAN configuration.
  const odometry::OdometryIntegratorStats* odometry_stats() const {
    return integrator_ ? &integrator_->stats() : nullptr;
  }
  const SensorToScanOptions& options() const { return options_; }

 private:
  SensorToScanOptions options_;
  ScanProjector projector_;
  std::optional<can::CanMessageDecoder> decoder_;
  std::optional<odometry::WheelOdometryModel> wheels_;
  std::optional<odometry::OdometryIntegrator> integrator_;
  MotionModel motion_model_;
  std::vector<TimedPoint3d> points_;
  SensorToScanStats stats_;
};

}  // namespace wsdf::runtime
