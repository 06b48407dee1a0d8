#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "core/common/stamped_pose2d.h"
#include "core/evaluation/summary_statistics.h"
#include "core/evaluation/trajectory_index.h"

namespace wsdf {

/// How the estimated trajectory is brought into the reference frame before the errors are taken.
enum class AteAlignment {
  kLeastSquares,  ///< SE(2) least squares over all matched positions (no scale; see AlignPointSets).
  kFirstPose,     ///< The first matched estimated pose is put onto its reference pose.
};

/// Options of ComputeAte.
struct AteOptions {
  /// An estimated pose is matched to the reference pose with the nearest stamp if that stamp is at most
  /// this far away, seconds.
  double max_time_difference_s = 0.01;
  /// Alignment of the estimate onto the reference.
  AteAlignment alignment = AteAlignment::kLeastSquares;

  /// Empty when valid, else what is wrong.
  std::string Validate() const;
};

/// Absolute trajectory error after alignment. Value type.
struct AteResult {
  std::string error;            ///< Empty on success; else why no ATE could be computed (e.g. no matches).
  std::size_t matched = 0;      ///< Estimated poses with a reference pose within the tolerance.
  std::size_t unmatched = 0;    ///< Estimated poses without one (ignored).
  Pose2D T_reference_estimate;  ///< The alignment applied to the estimate.
  SummaryStatistics
      translation_m;  ///< |p_ref - T_reference_estimate * p_est|, metres (rmse, mean, median, max).
  SummaryStatistics rotation_deg;  ///< |wrap(yaw_ref - aligned yaw_est)|, degrees (rmse = rotational RMSE).

  bool ok() const { return error.empty(); }
};

/// Associates every estimated pose with the nearest reference stamp, aligns, and measures the remaining
/// translational and rotational errors (Sturm et al. 2012 ATE, restricted to SE(2)). Invalid options
/// are a programmer error (asserted). Pure function.
AteResult ComputeAte(std::span<const StampedPose2D> estimate, const TrajectoryIndex& reference,
                     const AteOptions& options);

}  // namespace wsdf
