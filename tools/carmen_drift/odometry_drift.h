#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.h"

namespace wsdf {

/// How to corrupt a log's odometry (the errors of a badly calibrated wheel base, as on the logs the system is
/// judged on): every increment between consecutive scans is scaled, turned by a heading bias proportional to
/// the distance driven, and disturbed by Gaussian noise; some scans are dropped.
struct OdometryDriftOptions {
  double scale_error = 0.0;             ///< Translation scale − 1 (0.03 = odometry reports 3 % too far).
  double heading_bias_deg_per_m = 0.0;  ///< Extra yaw per metre driven, degrees.
  double noise_m_per_m = 0.0;           ///< σ of translation noise per metre of increment.
  double noise_deg_per_m = 0.0;         ///< σ of yaw noise per metre of increment, degrees.
  double drop_probability = 0.0;        ///< Each scan is dropped with this probability.
  std::uint32_t seed = 1;               ///< Fixed seed: the same options give the same log.

  std::string Validate() const;
};

/// Applies the drift to a sequence of odometry poses (one per scan; nullopt where a scan has none, which
/// stays nullopt). Returns the drifted poses and, in `keep`, whether each scan survives the dropping. Pure
/// and deterministic for a given seed.
std::vector<std::optional<Pose2D>> DriftOdometry(const std::vector<std::optional<Pose2D>>& odometry,
                                                 const OdometryDriftOptions& options,
                                                 std::vector<bool>* keep);

}  // namespace wsdf
