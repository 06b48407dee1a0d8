#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "core/common/pose2d.h"

namespace wsdf {

/// The front-end's online calibration of wheel odometry (OdometryCalibrator).
struct OdometryCalibrationOptions {
  bool enabled = false;
  /// The estimate is applied once the steps it was learnt from cover this much odometry distance.
  double min_distance_m = 10.0;
  /// Steps shorter than this say little about a scale or a bias per metre and are left out.
  double min_step_m = 0.1;
  /// A step whose match disagrees with the corrected odometry by more than this (a slip, a stale odometry,
  /// a wrong match) is left out.
  double max_translation_residual_m = 0.3;
  double max_rotation_residual_rad = 0.17453292519943295;  // 10°
  /// The scale is learnt only from steps whose match sees the direction of travel: its σ along the step at
  /// most this many times its σ in the best-constrained direction (not along a corridor's axis).
  double max_along_track_sigma_ratio = 2.0;
  /// The estimate is clamped to 1 ± max_scale_correction and ± max_heading_bias_rad_per_m.
  double max_scale_correction = 0.2;
  double max_heading_bias_rad_per_m = 0.17453292519943295;  // 10°/m
  double max_rotation_scale_correction = 0.2;

  std::string Validate() const;
};

/// Learns a wheel odometry's scale s, heading bias b (radians per metre driven) and rotation scale error c
/// from the front-end's own matches, and corrects each odometry step to (s·x, s·y, θ − b·|t| − c·θ) once it
/// has learnt enough. The scale error (tyre radius, load), the heading bias (unequal tyres) and the rotation
/// scale (wheel base) of wheel odometry are nearly constant; where the scan cannot see the motion (along a
/// corridor) the match is held at the odometry by its prior, so an uncorrected scale or bias goes straight
/// into the map. Least squares over every accepted step: (b, c) fit θ_odom − θ_match = b·d + c·θ_odom (a
/// small ridge keeps them at 0 until the steps tell them apart), s = Σ(u·t_match)·d / Σd² with u the odometry
/// step's direction and d its length. A rotation scale error fitted as a bias per metre would turn long
/// straight steps. Off by default: over the drifting logs it fixed some and broke others at single long
/// steps (docs/BENCHMARKS.md §9.15). Pure computation, deterministic.
class OdometryCalibrator {
 public:
  explicit OdometryCalibrator(const OdometryCalibrationOptions& options);

  /// `raw_step` corrected by the estimate (unchanged until the estimate is applied, or when disabled).
  Pose2D Correct(const Pose2D& raw_step) const;
  /// One matched scan: `raw_step` the odometry's increment since the previous scan, `matched_step` the
  /// front-end's (both in the previous scan's base frame), `translation_covariance` the match's covariance
  /// of the translation in that frame.
  void Observe(const Pose2D& raw_step, const Pose2D& matched_step,
               const Eigen::Matrix2d& translation_covariance);

  bool applied() const;
  double scale() const { return applied() ? scale_ : 1.0; }
  double heading_bias_rad_per_m() const { return applied() ? heading_bias_rad_per_m_ : 0.0; }
  double rotation_scale_error() const { return applied() ? rotation_scale_error_ : 0.0; }
  std::size_t steps_used_for_heading() const { return heading_steps_; }
  std::size_t steps_used_for_scale() const { return scale_steps_; }

 private:
  OdometryCalibrationOptions options_;
  double sum_dd_ = 0.0, sum_dt_ = 0.0, sum_tt_ = 0.0, sum_rd_ = 0.0, sum_rt_ = 0.0;  // d, θ_odom, residual r
  double scale_numerator_ = 0.0, scale_denominator_ = 0.0;
  double heading_distance_m_ = 0.0, scale_distance_m_ = 0.0;
  std::size_t heading_steps_ = 0, scale_steps_ = 0;
  double scale_ = 1.0;
  double heading_bias_rad_per_m_ = 0.0;
  double rotation_scale_error_ = 0.0;
};

}  // namespace wsdf
