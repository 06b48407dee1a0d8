#include "core/front_end/odometry_calibrator.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace wsdf {

std::string OdometryCalibrationOptions::Validate() const {
  if (!(min_distance_m >= 0.0) || !(min_step_m > 0.0))
    return "odometry_calibration: min_distance_m must be >= 0 and min_step_m > 0";
  if (!(max_translation_residual_m > 0.0) || !(max_rotation_residual_rad > 0.0))
    return "odometry_calibration: max residuals must be > 0";
  if (!(max_along_track_sigma_ratio >= 1.0))
    return "odometry_calibration: max_along_track_sigma_ratio must be >= 1";
  if (!(max_scale_correction >= 0.0 && max_scale_correction < 1.0))
    return "odometry_calibration: max_scale_correction must be in [0, 1)";
  if (!(max_heading_bias_rad_per_m >= 0.0)) return "odometry_calibration: max_heading_bias must be >= 0";
  if (!(max_rotation_scale_correction >= 0.0 && max_rotation_scale_correction < 1.0))
    return "odometry_calibration: max_rotation_scale_correction must be in [0, 1)";
  return {};
}

OdometryCalibrator::OdometryCalibrator(const OdometryCalibrationOptions& options) : options_(options) {
  assert(options.Validate().empty());
}

bool OdometryCalibrator::applied() const {
  return options_.enabled && heading_distance_m_ >= options_.min_distance_m;
}

Pose2D OdometryCalibrator::Correct(const Pose2D& raw_step) const {
  if (!applied()) return raw_step;
  const double distance_m = raw_step.translation().norm();
  return Pose2D(scale() * raw_step.translation(), raw_step.yaw() - heading_bias_rad_per_m() * distance_m -
                                                      rotation_scale_error() * raw_step.yaw());
}

void OdometryCalibrator::Observe(const Pose2D& raw_step, const Pose2D& matched_step,
                                 const Eigen::Matrix2d& translation_covariance) {
  if (!options_.enabled) return;
  const double d = raw_step.translation().norm();
  if (!(d >= options_.min_step_m)) return;
  const Pose2D predicted = Correct(raw_step);
  const Pose2D residual = predicted.inverse() * matched_step;
  if (!(residual.translation().norm() <= options_.max_translation_residual_m) ||
      !(std::abs(residual.yaw()) <= options_.max_rotation_residual_rad))
    return;
  // Heading: every step whose match fits. θ_odom − θ_match = b·d + c·θ_odom.
  const double yaw_difference = std::remainder(raw_step.yaw() - matched_step.yaw(), 2.0 * std::numbers::pi);
  const double t = raw_step.yaw();
  sum_dd_ += d * d;
  sum_dt_ += d * t;
  sum_tt_ += t * t;
  sum_rd_ += yaw_difference * d;
  sum_rt_ += yaw_difference * t;
  heading_distance_m_ += d;
  ++heading_steps_;
  // Scale: only where the match sees the direction of travel.
  const Eigen::Vector2d u = raw_step.translation() / d;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(
      0.5 * (translation_covariance + translation_covariance.transpose()));
  const double lambda_min = eigen.eigenvalues()(0);
  const double along = u.dot(translation_covariance * u);
  const double ratio = options_.max_along_track_sigma_ratio;
  if (eigen.info() == Eigen::Success && lambda_min > 0.0 && std::isfinite(along) &&
      along <= ratio * ratio * lambda_min) {
    scale_numerator_ += u.dot(matched_step.translation()) * d;
    scale_denominator_ += d * d;
    scale_distance_m_ += d;
    ++scale_steps_;
  }
  // Ridge: 0.1 m² and 0.1 rad² of evidence that b and c are 0.
  Eigen::Matrix2d normal;
  normal << sum_dd_ + 0.1, sum_dt_, sum_dt_, sum_tt_ + 0.1;
  const Eigen::Vector2d bc = normal.ldlt().solve(Eigen::Vector2d(sum_rd_, sum_rt_));
  heading_bias_rad_per_m_ =
      std::clamp(bc(0), -options_.max_heading_bias_rad_per_m, options_.max_heading_bias_rad_per_m);
  rotation_scale_error_ =
      std::clamp(bc(1), -options_.max_rotation_scale_correction, options_.max_rotation_scale_correction);
  if (scale_distance_m_ >= options_.min_distance_m) {
    scale_ = std::clamp(scale_numerator_ / scale_denominator_, 1.0 - options_.max_scale_correction,
                        1.0 + options_.max_scale_correction);
  }
}

}  // namespace wsdf
