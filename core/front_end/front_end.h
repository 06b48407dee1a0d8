#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/front_end/motion_filter.h"
#include "core/front_end/odometry_calibrator.h"
#include "core/front_end/scan_filter.h"
#include "core/front_end/wide_search.h"
#include "core/matching/hector_gn_matcher.h"
#include "core/matching/scan_match_result.h"
#include "core/matching/scan_to_map_matcher.h"
#include "core/matching/wsdf_lm_matcher.h"
#include "core/submaps/active_submaps.h"

namespace wsdf {

enum class FrontEndKind { kWsdfLm, kHectorGn };

std::string_view ToString(FrontEndKind kind);
/// "wsdf-lm" or "hector-gn"; false for anything else.
bool ParseFrontEndKind(std::string_view name, FrontEndKind* kind);

struct FrontEndOptions {
  FrontEndKind kind = FrontEndKind::kWsdfLm;
  ScanFilterOptions scan_filter;
  WsdfLmMatcherOptions wsdf_lm;
  HectorGnMatcherOptions hector_gn;
  MotionFilterOptions motion_filter;
  /// Use the odometry increment as the initial guess; else a constant-velocity prediction.
  bool use_odometry = true;
  /// Without odometry: predict with the last velocity (true) or assume no motion (false).
  bool constant_velocity = true;
  /// Also match from the constant-velocity and no-motion predictions when they differ from the primary one by
  /// more than `alternative_min_difference_m/rad`, and keep the match with the lowest cost. This rescues
  /// scans whose odometry is stale or jumps (the CSAIL log has both), at the price of extra matches.
  bool try_alternative_predictions = true;
  double alternative_min_difference_m = 0.05;
  double alternative_min_difference_rad = 0.035;
  /// With odometry, the no-motion alternative is tried only when the odometry moved less than this since the
  /// previous scan (0: always). Wheel odometry's distance is off by a few per cent, so "the robot did not
  /// move" after a metre of odometry is a stale or jumping odometry that CSAIL's steps of ~0.1 m show, not
  /// what a scan 1 m on needs; there, in a corridor, the previous pose fits as well as the next and won on
  /// cost (the issue-7 weakness). docs/BENCHMARKS.md §9.13: over 51 drifting logs such stalls 57 → 9 and
  /// ATE summed 11.25 → 8.48 m; CSAIL unchanged (no odometry step reaches 1 m; 0.5 m broke a jump there).
  double no_motion_max_odometry_step_m = 1.0;
  /// With odometry, the choice between the predictions' matches also weighs how far each match lies from the
  /// odometry prediction: score = cost / σ² + ½·(|Δt|²/σ_t² + Δθ²/σ_θ²), σ² the best match's residual
  /// variance, σ_t/σ_θ these standard deviations of the odometry increment. Flat or repetitive corridors
  /// otherwise let the no-motion prediction win on cost alone. 0 disables the prior (the lowest cost wins).
  /// Defaults measured in docs/BENCHMARKS.md (aces 0.98 → 0.20 m ATE, CSAIL unchanged). σ_t 0.6 → 0.5 m
  /// (§9.16): a scan entering unvisited ground on intel@V chose a match 0.7 m and 10° from a 1 m odometry
  /// step over one 0.04 m from it, by 0.3 in score; over the 69 drifting logs ATE summed 11.41 → 10.33 m, 67
  /// → 68 below 0.5 m, CSAIL byte-identical. The margin is thin: 0.45 and 0.3 break other logs (§9.16).
  double odometry_prior_sigma_m = 0.5;
  double odometry_prior_sigma_rad = 0.1;
  /// With odometry, the odometry prediction is also a prior inside every match (MatchPrior: weights per
  /// scan point, per m² and rad²), so that a match cannot slide far along a direction the scan does not see
  /// (a corridor's axis) while the walls still decide across it. 0: off. The translation weight was chosen
  /// over 22 drifting variants of intel and aces (docs/BENCHMARKS.md §9.4: --slam logs below 0.5 m ATE
  /// 8 → 17). The rotation weight is for a scan that did not move and falls with the step (below): 0.05
  /// at a standstill, 0.0125 at 0.1 m, 0.0004 at 1 m, where wheel odometry's heading error is what the
  /// rotation hypotheses below are for. It holds a turn on the spot to the odometry where the scan alone
  /// under-turns (freiburg-079's drifting variants B and K: 3.9 m → 0.1 m ATE); over 51 drifting logs
  /// with 40 m submaps, 44 → 48 below 0.5 m ATE, CSAIL --slam all 0.0297 → 0.0299 m, long 0.0460 →
  /// 0.0456 m (docs/BENCHMARKS.md §9.11).
  double match_prior_translation_weight = 0.01;
  double match_prior_rotation_weight = 0.05;
  /// With this > 0 the rotation weight is for a scan that did not move, and falls as the odometry's heading
  /// error grows with the step: w_θ / (1 + |Δt|/this)², |Δt| the odometry's translation since the previous
  /// scan. 0: the same weight for every step.
  double match_prior_rotation_falloff_m = 0.1;
  /// match_prior_rotation_weight after the falloff, for an odometry step of `odometry_step_m`.
  double MatchPriorRotationWeight(double odometry_step_m) const;
  /// With odometry, also match from the odometry prediction turned by ± each of these angles about the base
  /// frame, when the odometry increment since the previous scan is at least
  /// `rotation_hypotheses_min_motion_m` or `rotation_hypotheses_min_motion_rad` (the heading error of wheel
  /// odometry grows with the motion). The choice between the matches is the odometry-prior score above. On
  /// logs with scans ~1 m apart a heading error of 10–15° leaves the odometry match in a local minimum (the
  /// matcher's basin is a few degrees) and the no-motion guess won instead. docs/BENCHMARKS.md §9.2: on
  /// intel, aces and their drifting variants --slam ATE summed over 10 logs 41.9 → 10.4 m; [7, 14, 21]° won
  /// there but failed a held-out log. Empty: off. Part of the alternatives: only with
  /// `try_alternative_predictions`.
  std::vector<double> rotation_hypotheses_rad = {0.17453292519943295, 0.3490658503988659};  // 10°, 20°
  double rotation_hypotheses_min_motion_m = 0.3;
  double rotation_hypotheses_min_motion_rad = 0.15;
  /// After a long step, a branch-and-bound search around the odometry prediction when the match does not
  /// fit the submap (WideSearchOptions; on from 1 m steps, docs/BENCHMARKS.md §9.12).
  WideSearchOptions wide_search;
  /// Learn the odometry's scale and heading bias from the matches and correct its steps with them (off by
  /// default, docs/BENCHMARKS.md §9.15).
  OdometryCalibrationOptions odometry_calibration;
  /// A match that moves the pose further than this from the prediction is rejected, metres / radians.
  double max_correction_m = 1.0;
  double max_correction_rad = 0.6;
  /// The sensor's pose in the robot's base frame.
  Pose2D T_base_sensor;
  /// Match against two overlapping active submaps instead of one ever-growing map (off by default: the
  /// front-end-only mode; the SLAM back-end turns it on).
  SubmapOptions submaps;

  std::string Validate() const;
};

/// Where the initial guess for a scan came from.
enum class PredictionSource {
  kFirstScan,
  kOdometry,
  kRotatedOdometry,
  kWideSearch,
  kConstantVelocity,
  kPreviousPose
};

/// What the front-end did with one scan.
struct FrontEndResult {
  SensorTime stamp{};
  Pose2D T_map_base;  ///< The estimated robot pose.
  Pose2D predicted_T_map_base;
  PredictionSource prediction = PredictionSource::kFirstScan;
  /// Meaningless for the first scan (nothing to match against). When several predictions were screened on the
  /// coarse levels, `initial_cost` is the finest level's cost where the refinement of the best one started.
  ScanMatchResult match;
  bool matched = false;   ///< The match was used (else the prediction was kept).
  bool inserted = false;  ///< The scan went into the map (never after a match rejected as implausible).
  ScanFilterStats filter;
  /// With submaps: where the inserted scan went, and the submap it completed (empty otherwise).
  SubmapInsertion submap_insertion;
};

/// Counters over the whole run.
struct FrontEndStats {
  std::size_t scans = 0;
  std::size_t inserted = 0;
  std::size_t matches_rejected = 0;             ///< Unusable matches or corrections beyond the limits.
  std::size_t alternative_predictions_won = 0;  ///< Scans where an alternative prediction matched best.
  std::size_t long_steps_checked = 0;           ///< WideSearchOptions: long steps checked ...
  std::size_t long_steps_lost = 0;              ///< ... whose pose did not fit the submap ...
  std::size_t long_steps_recovered = 0;         ///< ... and got the wide search's pose instead.
  std::size_t out_of_order = 0;                 ///< Scans older than the previous one, dropped.
  /// FrontEndOptions::odometry_calibration: the estimate in use (1 and 0 until it is applied).
  bool odometry_calibration_applied = false;
  double odometry_scale = 1.0;
  double odometry_heading_bias_rad_per_m = 0.0;
  double odometry_rotation_scale_error = 0.0;  ///< c: a turn θ of the odometry is (1 − c)·θ.
  ScanFilterStats filter;                      ///< Sums over all scans.
};

/// The real-time front-end (the facade the daemon and the tools call): filters each scan, predicts its pose
/// from odometry (or constant velocity), matches it to the map, and inserts it when the motion filter says
/// so. Pure computation; not thread-safe (one thread feeds it).
class FrontEnd {
 public:
  explicit FrontEnd(const FrontEndOptions& options);

  /// Processes one scan. `T_odom_base` is the odometry pose at the scan's stamp, if any.
  /// Returns nullopt for a scan older than the previous one (counted in stats().out_of_order).
  std::optional<FrontEndResult> AddScan(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base);

  const FrontEndStats& stats() const { return stats_; }
  /// The map the next scan is matched against (the older active submap when submaps are on); nullptr
  /// before the first scan with submaps on.
  const ScanToMapMatcher* matcher() const;
  /// Bytes of the map pyramid (both active submaps when submaps are on).
  std::size_t MemoryBytes() const;
  const FrontEndOptions& options() const { return options_; }
  const OdometryCalibrator& odometry_calibrator() const { return odometry_calibrator_; }

  /// An empty map of the kind and options `options` match against (each of its submaps has one).
  static std::unique_ptr<ScanToMapMatcher> MakeMatcher(const FrontEndOptions& options);

 private:
  struct Prediction {
    Pose2D T_map_base;
    PredictionSource source;
  };
  /// The odometry increment since the previous scan, when odometry is used and both poses are known.
  std::optional<Pose2D> OdometryStep(const std::optional<Pose2D>& T_odom_base) const;
  /// The primary prediction first (the odometry's when `odometry_step`, the scan's OdometryStep, is set),
  /// then the alternatives worth trying.
  std::vector<Prediction> Predictions(SensorTime stamp, const std::optional<Pose2D>& odometry_step) const;
  std::optional<Pose2D> ConstantVelocityPrediction(SensorTime stamp) const;
  /// Whether the odometry increment `step` is large enough for FrontEndOptions::rotation_hypotheses_rad.
  bool WantsRotationHypotheses(const Pose2D& step) const;
  /// WideSearchOptions, after the scan's own choice: replaces `result`'s pose by the wide search's when it
  /// does not fit the matching submap. `odometry` is the odometry prediction, `step_m` its step.
  void RecoverLongStep(std::span<const Eigen::Vector2d> points_sensor, const Prediction& odometry,
                       double step_m, FrontEndResult* result, bool* any_usable);
  bool AcceptMatch(const ScanMatchResult& match, const Pose2D& predicted_T_map_sensor) const;
  /// The index of the match with the best cost-plus-odometry-prior score (`lowest_cost` when the prior is
  /// off).
  std::size_t ChooseWithOdometryPrior(const Pose2D& odometry_T_map_sensor,
                                      const std::vector<std::optional<ScanMatchResult>>& matches,
                                      std::size_t lowest_cost) const;

  FrontEndOptions options_;
  void Insert(const FilteredScan& filtered, const Pose2D& T_map_base, FrontEndResult* result);

  std::unique_ptr<ScanToMapMatcher> matcher_;    // front-end-only mode
  std::optional<ActiveSubmaps> active_submaps_;  // submaps mode
  MotionFilter motion_filter_;
  OdometryCalibrator odometry_calibrator_;
  FrontEndStats stats_;
  // State of the previous scans, for the prediction.
  std::optional<SensorTime> last_stamp_;
  Pose2D last_T_map_base_;
  std::optional<Pose2D> last_T_odom_base_;
  std::optional<SensorTime> previous_stamp_;
  Pose2D previous_T_map_base_;
};

}  // namespace wsdf
