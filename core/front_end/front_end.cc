#include "core/front_end/front_end.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <Eigen/Geometry>

#include "core/matching/match_prior.h"

namespace wsdf {
namespace {

void Accumulate(const ScanFilterStats& scan, ScanFilterStats* total) {
  total->beams += scan.beams;
  total->kept += scan.kept;
  total->non_finite += scan.non_finite;
  total->negative += scan.negative;
  total->too_short += scan.too_short;
  total->no_return += scan.no_return;
  total->too_long += scan.too_long;
}

}  // namespace

std::unique_ptr<ScanToMapMatcher> FrontEnd::MakeMatcher(const FrontEndOptions& options) {
  if (options.kind == FrontEndKind::kHectorGn) return std::make_unique<HectorGnMatcher>(options.hector_gn);
  return std::make_unique<WsdfLmMatcher>(options.wsdf_lm);
}

std::string_view ToString(FrontEndKind kind) {
  return kind == FrontEndKind::kHectorGn ? "hector-gn" : "wsdf-lm";
}

bool ParseFrontEndKind(std::string_view name, FrontEndKind* kind) {
  if (name == "wsdf-lm")
    *kind = FrontEndKind::kWsdfLm;
  else if (name == "hector-gn")
    *kind = FrontEndKind::kHectorGn;
  else
    return false;
  return true;
}

std::string FrontEndOptions::Validate() const {
  for (const std::string& error :
       {scan_filter.Validate(), kind == FrontEndKind::kWsdfLm ? wsdf_lm.Validate() : hector_gn.Validate(),
        motion_filter.Validate()}) {
    if (!error.empty()) return error;
  }
  if (const std::string error = submaps.Validate(); !error.empty()) return error;
  if (const std::string error = wide_search.Validate(); !error.empty()) return error;
  if (const std::string error = odometry_calibration.Validate(); !error.empty()) return error;
  if (!(max_correction_m > 0.0) || !(max_correction_rad > 0.0)) return "max_correction_m/rad must be > 0";
  if (!(no_motion_max_odometry_step_m >= 0.0)) return "no_motion_max_odometry_step_m must be >= 0";
  if (!(match_prior_translation_weight >= 0.0) || !(match_prior_rotation_weight >= 0.0))
    return "match_prior_translation_weight and match_prior_rotation_weight must be >= 0";
  if (!(match_prior_rotation_falloff_m >= 0.0)) return "match_prior_rotation_falloff_m must be >= 0";
  if (!(odometry_prior_sigma_m >= 0.0) || !(odometry_prior_sigma_rad > 0.0))
    return "odometry_prior_sigma_m must be >= 0 and odometry_prior_sigma_rad > 0";
  for (const double angle_rad : rotation_hypotheses_rad) {
    if (!(angle_rad > 0.0 && angle_rad < std::numbers::pi))
      return "rotation_hypotheses must be in (0, 180) degrees";
  }
  if (!(rotation_hypotheses_min_motion_m >= 0.0) || !(rotation_hypotheses_min_motion_rad >= 0.0))
    return "rotation_hypotheses_min_motion_m/rad must be >= 0";
  return {};
}

double FrontEndOptions::MatchPriorRotationWeight(double odometry_step_m) const {
  if (!(match_prior_rotation_falloff_m > 0.0)) return match_prior_rotation_weight;
  const double growth = 1.0 + odometry_step_m / match_prior_rotation_falloff_m;
  return match_prior_rotation_weight / (growth * growth);
}

FrontEnd::FrontEnd(const FrontEndOptions& options)
    : options_(options),
      motion_filter_(options.motion_filter),
      odometry_calibrator_(options.odometry_calibration) {
  assert(options.Validate().empty());
  if (options.submaps.enabled()) {
    active_submaps_.emplace(options.submaps, [options] { return MakeMatcher(options); });
  } else {
    matcher_ = MakeMatcher(options);
  }
}

const ScanToMapMatcher* FrontEnd::matcher() const {
  return active_submaps_.has_value() ? active_submaps_->matching_map() : matcher_.get();
}

std::size_t FrontEnd::MemoryBytes() const {
  return active_submaps_.has_value() ? active_submaps_->MemoryBytes() : matcher_->MemoryBytes();
}

void FrontEnd::Insert(const FilteredScan& filtered, const Pose2D& T_map_base, FrontEndResult* result) {
  const Pose2D T_map_sensor = T_map_base * options_.T_base_sensor;
  if (active_submaps_.has_value()) {
    result->submap_insertion =
        active_submaps_->Insert(filtered.points_sensor, filtered.ranges_m, T_map_sensor);
  } else {
    matcher_->Insert(filtered.points_sensor, filtered.ranges_m, T_map_sensor);
  }
}

std::optional<Pose2D> FrontEnd::ConstantVelocityPrediction(SensorTime stamp) const {
  if (!previous_stamp_.has_value()) return std::nullopt;
  const double last_interval_s = ToSeconds(*last_stamp_ - *previous_stamp_);
  if (!(last_interval_s > 0.0)) return std::nullopt;
  const Pose2D delta = previous_T_map_base_.inverse() * last_T_map_base_;
  const double ratio = std::clamp(ToSeconds(stamp - *last_stamp_) / last_interval_s, 0.0, 3.0);
  return last_T_map_base_ * Pose2D(ratio * delta.translation(), ratio * delta.yaw());
}

std::optional<Pose2D> FrontEnd::OdometryStep(const std::optional<Pose2D>& T_odom_base) const {
  if (!options_.use_odometry || !T_odom_base.has_value() || !last_T_odom_base_.has_value())
    return std::nullopt;
  return odometry_calibrator_.Correct(last_T_odom_base_->inverse() * *T_odom_base);
}

std::vector<FrontEnd::Prediction> FrontEnd::Predictions(SensorTime stamp,
                                                        const std::optional<Pose2D>& odometry_step) const {
  std::vector<Prediction> predictions;
  bool no_motion = true;
  if (odometry_step.has_value()) {
    const Pose2D& step = *odometry_step;
    no_motion = !(options_.no_motion_max_odometry_step_m > 0.0) ||
                step.translation().norm() < options_.no_motion_max_odometry_step_m;
    const Pose2D odometry = last_T_map_base_ * step;
    predictions.push_back({odometry, PredictionSource::kOdometry});
    if (options_.try_alternative_predictions && WantsRotationHypotheses(step)) {
      for (const double angle_rad : options_.rotation_hypotheses_rad) {
        for (const double sign : {1.0, -1.0})
          predictions.push_back(
              {odometry * Pose2D(0.0, 0.0, sign * angle_rad), PredictionSource::kRotatedOdometry});
      }
    }
  }
  const bool alternatives = predictions.empty() || options_.try_alternative_predictions;
  if (alternatives && options_.constant_velocity) {
    if (const std::optional<Pose2D> cv = ConstantVelocityPrediction(stamp)) {
      predictions.push_back({*cv, PredictionSource::kConstantVelocity});
    }
  }
  if (alternatives && no_motion) predictions.push_back({last_T_map_base_, PredictionSource::kPreviousPose});
  // Keep the first prediction and those that differ enough from every one kept before them.
  std::vector<Prediction> distinct;
  for (const Prediction& p : predictions) {
    const bool is_new = std::all_of(distinct.begin(), distinct.end(), [&](const Prediction& kept) {
      const Pose2D d = kept.T_map_base.inverse() * p.T_map_base;
      return d.translation().norm() > options_.alternative_min_difference_m ||
             std::abs(d.yaw()) > options_.alternative_min_difference_rad;
    });
    if (is_new) distinct.push_back(p);
    if (!options_.try_alternative_predictions) break;
  }
  return distinct;
}

bool FrontEnd::WantsRotationHypotheses(const Pose2D& step) const {
  return !options_.rotation_hypotheses_rad.empty() &&
         (step.translation().norm() >= options_.rotation_hypotheses_min_motion_m ||
          std::abs(step.yaw()) >= options_.rotation_hypotheses_min_motion_rad);
}

void FrontEnd::RecoverLongStep(std::span<const Eigen::Vector2d> points_sensor, const Prediction& odometry,
                               double step_m, FrontEndResult* result, bool* any_usable) {
  const Submap* submap = active_submaps_.has_value() ? active_submaps_->matching_submap() : nullptr;
  if (submap == nullptr) return;
  const ProbabilityGrid grid = ProbabilityGrid::FromOccupancyGrid(submap->grid());
  if (grid.empty()) return;
  ++stats_.long_steps_checked;
  const WideSearch search(grid, points_sensor, options_.wide_search);
  const Pose2D own_T_map_sensor =
      result->matched ? result->match.T_map_sensor : result->predicted_T_map_base * options_.T_base_sensor;
  if (search.Fits(own_T_map_sensor)) return;
  ++stats_.long_steps_lost;
  const BranchAndBoundResult found = search.Search(odometry.T_map_base * options_.T_base_sensor, step_m);
  if (!found.found) return;
  // Refined without the odometry prior: the odometry has just been shown wrong.
  const ScanToMapMatcher& map = *matcher();
  const ScanMatchResult match = map.MatchLevels(points_sensor, found.T_map_sensor, map.levels() - 1, 0);
  const bool accepted = AcceptMatch(match, found.T_map_sensor);
  // A refinement that ran off keeps the front-end's own pose; one with too little of the front-end's map
  // under the scan to refine (a step into a new area) leaves the search's pose as the prediction.
  if (!accepted && match.usable()) return;
  ++stats_.long_steps_recovered;
  *any_usable = *any_usable || match.usable();
  result->predicted_T_map_base = found.T_map_sensor * options_.T_base_sensor.inverse();
  result->prediction = PredictionSource::kWideSearch;
  result->matched = accepted;
  if (accepted) result->match = match;
}

bool FrontEnd::AcceptMatch(const ScanMatchResult& match, const Pose2D& predicted_T_map_sensor) const {
  if (!match.usable()) return false;
  const Pose2D correction = predicted_T_map_sensor.inverse() * match.T_map_sensor;
  return correction.translation().norm() <= options_.max_correction_m &&
         std::abs(correction.yaw()) <= options_.max_correction_rad;
}

std::size_t FrontEnd::ChooseWithOdometryPrior(const Pose2D& odometry_T_map_sensor,
                                              const std::vector<std::optional<ScanMatchResult>>& matches,
                                              std::size_t lowest_cost) const {
  if (!(options_.odometry_prior_sigma_m > 0.0)) return lowest_cost;
  const ScanMatchResult& reference = *matches[lowest_cost];
  if (reference.points_in_map <= 3 || !(reference.final_cost > 0.0)) return lowest_cost;
  const double residual_variance =
      2.0 * reference.final_cost / static_cast<double>(reference.points_in_map - 3);
  const double inverse_sigma_m = 1.0 / options_.odometry_prior_sigma_m;
  const double inverse_sigma_rad = 1.0 / options_.odometry_prior_sigma_rad;
  std::size_t best = lowest_cost;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < matches.size(); ++i) {
    if (!matches[i].has_value()) continue;
    const Pose2D delta = odometry_T_map_sensor.inverse() * matches[i]->T_map_sensor;
    const double prior = 0.5 * (delta.translation().squaredNorm() * inverse_sigma_m * inverse_sigma_m +
                                delta.yaw() * delta.yaw() * inverse_sigma_rad * inverse_sigma_rad);
    const double score = matches[i]->final_cost / residual_variance + prior;
    if (score < best_score) {
      best_score = score;
      best = i;
    }
  }
  return best;
}

std::optional<FrontEndResult> FrontEnd::AddScan(const LaserScan& scan,
                                                const std::optional<Pose2D>& T_odom_base) {
  if (last_stamp_.has_value() && scan.stamp < *last_stamp_) {
    ++stats_.out_of_order;
    return std::nullopt;
  }
  FrontEndResult result;
  result.stamp = scan.stamp;
  const FilteredScan filtered = FilterScan(scan, options_.scan_filter);
  result.filter = filtered.stats;
  Accumulate(filtered.stats, &stats_.filter);
  ++stats_.scans;

  bool insertable = true;
  if (last_stamp_.has_value() && matcher() != nullptr) {
    const ScanToMapMatcher& map = *matcher();
    const std::optional<Pose2D> odometry_step = OdometryStep(T_odom_base);
    const std::vector<Prediction> predictions = Predictions(scan.stamp, odometry_step);
    // Screen the predictions on the coarse levels, then refine the best one on the finest.
    const int screen_level = predictions.size() > 1 && map.levels() > 1 ? 1 : 0;
    const bool from_odometry = odometry_step.has_value();  // predictions.front() is the odometry's
    const double step_m = from_odometry ? odometry_step->translation().norm() : 0.0;
    std::optional<MatchPrior> prior;
    if (from_odometry &&
        (options_.match_prior_translation_weight > 0.0 || options_.match_prior_rotation_weight > 0.0)) {
      prior = MatchPrior{predictions.front().T_map_base * options_.T_base_sensor,
                         options_.match_prior_translation_weight, options_.MatchPriorRotationWeight(step_m)};
    }
    const MatchPrior* match_prior = prior.has_value() ? &*prior : nullptr;
    std::size_t best = 0;
    bool any_usable = false;
    std::vector<std::optional<ScanMatchResult>> matches(predictions.size());
    for (std::size_t i = 0; i < predictions.size(); ++i) {
      const Pose2D predicted_T_map_sensor = predictions[i].T_map_base * options_.T_base_sensor;
      const ScanMatchResult match = map.MatchLevels(filtered.points_sensor, predicted_T_map_sensor,
                                                    map.levels() - 1, screen_level, match_prior);
      any_usable = any_usable || match.usable();
      if (!AcceptMatch(match, predicted_T_map_sensor)) continue;
      matches[i] = match;
      if (!result.matched || match.final_cost < result.match.final_cost) {
        result.match = match;
        result.matched = true;
        best = i;
      }
    }
    if (result.matched && from_odometry) {
      best = ChooseWithOdometryPrior(predictions.front().T_map_base * options_.T_base_sensor, matches, best);
      result.match = *matches[best];
    }
    if (result.matched && screen_level > 0) {
      const Pose2D predicted_T_map_sensor = predictions[best].T_map_base * options_.T_base_sensor;
      ScanMatchResult refined =
          map.MatchLevels(filtered.points_sensor, result.match.T_map_sensor, 0, 0, match_prior);
      refined.iterations += result.match.iterations;
      result.matched = AcceptMatch(refined, predicted_T_map_sensor);
      result.match = refined;
    }
    if (result.matched && best > 0) ++stats_.alternative_predictions_won;
    result.predicted_T_map_base = predictions[best].T_map_base;
    result.prediction = predictions[best].source;
    if (options_.wide_search.enabled() && from_odometry && step_m >= options_.wide_search.min_motion_m)
      RecoverLongStep(filtered.points_sensor, predictions.front(), step_m, &result, &any_usable);
    if (!result.matched) ++stats_.matches_rejected;
    // A scan whose match converged somewhere implausible stays out of the map; one that had too little map
    // to match against (a new area) goes in at its predicted pose, or the map could never grow there.
    insertable = result.matched || !any_usable;
    result.T_map_base = result.matched ? result.match.T_map_sensor * options_.T_base_sensor.inverse()
                                       : result.predicted_T_map_base;
  }
  if (insertable && motion_filter_.ShouldInsert(scan.stamp, result.T_map_base)) {
    Insert(filtered, result.T_map_base, &result);
    result.inserted = true;
    ++stats_.inserted;
  }
  if (options_.odometry_calibration.enabled && result.matched && options_.use_odometry &&
      T_odom_base.has_value() && last_T_odom_base_.has_value() && last_stamp_.has_value()) {
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(last_T_map_base_.yaw()).toRotationMatrix();
    odometry_calibrator_.Observe(last_T_odom_base_->inverse() * *T_odom_base,
                                 last_T_map_base_.inverse() * result.T_map_base,
                                 R.transpose() * result.match.covariance.topLeftCorner<2, 2>() * R);
    stats_.odometry_calibration_applied = odometry_calibrator_.applied();
    stats_.odometry_scale = odometry_calibrator_.scale();
    stats_.odometry_heading_bias_rad_per_m = odometry_calibrator_.heading_bias_rad_per_m();
    stats_.odometry_rotation_scale_error = odometry_calibrator_.rotation_scale_error();
  }
  previous_stamp_ = last_stamp_;
  previous_T_map_base_ = last_T_map_base_;
  last_stamp_ = scan.stamp;
  last_T_map_base_ = result.T_map_base;
  if (T_odom_base.has_value()) last_T_odom_base_ = T_odom_base;
  return result;
}

}  // namespace wsdf
