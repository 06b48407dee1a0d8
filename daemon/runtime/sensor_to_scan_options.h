#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "core/scan_projection/scan_projection_options.h"

namespace wsdf::runtime {

/// Options of SensorToScan.
struct SensorToScanOptions {
  /// 3D → 2D projection (ring selection or height band, mount, bins, de-skew).
  ScanProjectionOptions projection;
  /// Odometry poses are extrapolated at the newest odometry velocity for at most this long past the newest
  /// wheel sample (CAN messages of the frame's last milliseconds may still be in flight), seconds.
  double max_extrapolation_s = 0.05;
  /// The odometry covers a frame (OdometryCovers) when its newest sample is at most this far before the
  /// frame's last point; the rest is extrapolated at the newest velocity. 0 waits for a sample at or past
  /// the last point: the same scan whatever CAN arrives later, at up to one odometry period of latency
  /// (~9 ms p50 with a 100 Hz wheel message). 0.012 (the default: one period plus a margin) projects a
  /// frame at once: 1x latency p99 15.6 -> 6.0 ms on an idle machine; with the back-end of
  /// docs/BENCHMARKS.md 9.2 it scores as well or better on the whole synthesised CSAIL recording and two
  /// drifted variants (8.10; with the earlier back-end it scored worse on two of three, 8.7). wsdf-offline
  /// follows the same rule. Seconds, at most max_extrapolation_s.
  double odometry_slack_s = 0.012;
  /// Frames with fewer points than this in bins are not turned into scans (counted), e.g. the partial
  /// first rotation of a stream or a frame of a LiDAR that lost most packets.
  std::uint64_t min_binned_points = 100;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const {
    if (std::string error = projection.Validate(); !error.empty()) return "projection: " + error;
    if (!std::isfinite(max_extrapolation_s) || max_extrapolation_s < 0.0 || max_extrapolation_s > 1.0)
      return "max_extrapolation_s must be in [0, 1]";
    if (!std::isfinite(odometry_slack_s) || odometry_slack_s < 0.0 || odometry_slack_s > max_extrapolation_s)
      return "odometry_slack_s must be in [0, max_extrapolation_s]";
    return "";
  }
};

}  // namespace wsdf::runtime
