#include "core/localisation/localiser.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "core/front_end/scan_filter.h"
#include "core/localisation/nearby_submaps_candidate_source.h"
#include "core/localisation/scan_grid_score.h"

namespace wsdf {

std::string_view ToString(LocalisationStatus status) {
  switch (status) {
    case LocalisationStatus::kUninitialised:
      return "uninitialised";
    case LocalisationStatus::kTracking:
      return "tracking";
    case LocalisationStatus::kLost:
      break;
  }
  return "lost";
}

BranchAndBoundOptions LocaliserOptions::DefaultRelocalisationOptions() {
  BranchAndBoundOptions options;
  options.window_x_m = 10.0;
  options.window_y_m = 10.0;
  options.window_yaw_rad = std::numbers::pi;
  options.min_score = 0.5;
  options.max_range_m = 15.0;  // fewer rotations (δθ grows with 1/d_max) for a search over all of them
  return options;
}

std::string LocaliserOptions::Validate() const {
  if (submaps_per_scan < 1) return "localisation.submaps_per_scan must be >= 1";
  if (!(min_score > 0.0 && min_score < 1.0)) return "localisation.min_score must be in (0, 1)";
  if (!(max_correction_m > 0.0) || !(max_correction_rad > 0.0))
    return "localisation.max_correction_m/rad must be > 0";
  if (lost_after_scans < 1) return "localisation.lost_after_scans must be >= 1";
  if (confirm_scans < 0) return "localisation.confirm_scans must be >= 0";
  if (relocalisation_candidates_per_scan < 1)
    return "localisation.relocalisation_candidates_per_scan must be >= 1";
  if (!(relocalisation_search_distance_m >= 0.0))
    return "localisation.relocalisation_search_distance_m must be >= 0";
  return relocalisation.Validate();
}

Localiser::Localiser(SlamState map, const LocaliserOptions& options,
                     std::unique_ptr<RelocalisationCandidateSource> candidates)
    : map_(std::move(map)), options_(options), candidates_(std::move(candidates)) {
  assert(options.Validate().empty());
  if (candidates_ == nullptr) {
    candidates_ = std::make_unique<NearbySubmapsCandidateSource>(options.relocalisation_search_distance_m,
                                                                 options.relocalisation_candidates_per_scan);
  }
  built_from_.resize(map_.submaps.size());
  for (const PoseGraphConstraint& c : map_.constraints) {
    if (c.kind != ConstraintKind::kIntraSubmap) continue;
    const auto submap = static_cast<std::size_t>(c.submap.value);
    const auto node = static_cast<std::size_t>(c.to_scan.value);
    if (submap < built_from_.size() && node < map_.nodes.size())
      built_from_[submap].push_back(map_.nodes[node].T_global_base.translation());
  }
  for (std::size_t i = 0; i < map_.submaps.size(); ++i) {
    grids_.push_back(ProbabilityGrid::FromOccupancyGrid(map_.submaps[i].submap->grid()));
    if (built_from_[i].empty()) built_from_[i].push_back(SubmapCentreGlobal(map_.submaps[i]));
  }
}

void Localiser::set_pose(const Pose2D& T_global_base) {
  has_pose_ = true;
  T_global_base_ = T_global_base;
  has_good_pose_ = true;
  last_good_T_global_base_ = T_global_base;
  has_odometry_ = false;  // the next odometry reading starts a new increment
  bad_scans_ = 0;
  confirming_ = 0;
  status_ = LocalisationStatus::kTracking;
}

void Localiser::Forget() {
  has_pose_ = false;
  has_good_pose_ = false;
  has_odometry_ = false;
  bad_scans_ = 0;
  confirming_ = 0;
  status_ = LocalisationStatus::kUninitialised;
}

std::size_t Localiser::MemoryBytes() const {
  std::size_t bytes = 0;
  for (const ProbabilityGrid& grid : grids_) bytes += grid.MemoryBytes();
  return bytes;
}

Pose2D Localiser::Predict(const std::optional<Pose2D>& T_odom_base) const {
  if (options_.use_odometry && has_odometry_ && T_odom_base.has_value())
    return T_global_base_ * (last_T_odom_base_.inverse() * *T_odom_base);
  return T_global_base_;
}

Localiser::Match Localiser::MatchInSubmap(std::size_t index, std::span<const Eigen::Vector2d> points_sensor,
                                          const Pose2D& initial_T_global_base) const {
  const SlamStateSubmap& submap = map_.submaps[index];
  const Pose2D T_global_grid = submap.T_global_grid();
  const Pose2D& T_base_sensor = map_.front_end.T_base_sensor;
  const ScanMatchResult result = submap.submap->matcher().Match(
      points_sensor, T_global_grid.inverse() * initial_T_global_base * T_base_sensor);
  Match match;
  if (!result.usable()) return match;
  match.T_global_base = T_global_grid * result.T_map_sensor * T_base_sensor.inverse();
  match.score = ScanGridScore(grids_[index], points_sensor, result.T_map_sensor);
  match.submap_id = submap.submap->id();
  match.good = match.score >= options_.min_score;
  return match;
}

Localiser::Match Localiser::Track(std::span<const Eigen::Vector2d> points_sensor,
                                  const Pose2D& predicted) const {
  std::vector<std::pair<double, std::size_t>> nearest;  // (squared distance to the nearest node, submap)
  for (std::size_t i = 0; i < built_from_.size(); ++i) {
    double best_m2 = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& position : built_from_[i])
      best_m2 = std::min(best_m2, (position - predicted.translation()).squaredNorm());
    nearest.emplace_back(best_m2, i);
  }
  const auto count = std::min(nearest.size(), static_cast<std::size_t>(options_.submaps_per_scan));
  std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(count), nearest.end());
  Match best;
  for (std::size_t k = 0; k < count; ++k) {
    Match match = MatchInSubmap(nearest[k].second, points_sensor, predicted);
    const Pose2D correction = predicted.inverse() * match.T_global_base;
    if (correction.translation().norm() > options_.max_correction_m ||
        std::abs(correction.yaw()) > options_.max_correction_rad)
      match.good = false;
    if (match.score > best.score && (match.good || !best.good)) best = match;
  }
  return best;
}

Localiser::Match Localiser::Relocalise(std::span<const Eigen::Vector2d> points_sensor) {
  const std::optional<Pose2D> hint =
      has_good_pose_ ? std::optional<Pose2D>(last_good_T_global_base_) : std::nullopt;
  Match best;
  const Pose2D& T_base_sensor = map_.front_end.T_base_sensor;
  for (const RelocalisationCandidate& candidate : candidates_->Candidates(map_, points_sensor, hint)) {
    if (candidate.submap_index >= map_.submaps.size()) continue;  // a faulty source: ignore the candidate
    if (candidate.verified && candidate.T_global_base_guess.has_value()) {
      const Match match =
          MatchInSubmap(candidate.submap_index, points_sensor, *candidate.T_global_base_guess);
      if (match.good && match.score > best.score) best = match;
      continue;
    }
    const Pose2D T_global_grid = map_.submaps[candidate.submap_index].T_global_grid();
    const BranchAndBoundScanMatcher matcher(grids_[candidate.submap_index], options_.relocalisation);
    ++stats_.relocalisation_searches;
    const BranchAndBoundResult coarse =
        candidate.T_global_base_guess.has_value()
            ? matcher.Match(T_global_grid.inverse() * *candidate.T_global_base_guess * T_base_sensor,
                            points_sensor)
            : matcher.MatchFullWindow(points_sensor);
    if (!coarse.found) continue;
    const Match match = MatchInSubmap(candidate.submap_index, points_sensor,
                                      T_global_grid * coarse.T_map_sensor * T_base_sensor.inverse());
    if (match.good && match.score > best.score) best = match;
  }
  return best;
}

void Localiser::Accept(const Match& match) {
  has_pose_ = true;
  T_global_base_ = match.T_global_base;
  has_good_pose_ = true;
  last_good_T_global_base_ = match.T_global_base;
  bad_scans_ = 0;
  status_ = LocalisationStatus::kTracking;
}

LocalisationResult Localiser::AddScan(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base) {
  ++stats_.scans;
  candidates_->Observe(scan, T_odom_base);
  const FilteredScan filtered = FilterScan(scan, map_.front_end.scan_filter);
  LocalisationResult result;
  result.stamp = scan.stamp;
  Match match;
  if (has_pose_ && !map_.submaps.empty()) {
    const Pose2D predicted = Predict(T_odom_base);
    T_global_base_ = predicted;  // dead reckoning unless a match corrects it
    match = Track(filtered.points_sensor, predicted);
  }
  if (status_ == LocalisationStatus::kTracking) {
    if (match.good) {
      Accept(match);
      ++stats_.tracked;
    } else if (++bad_scans_ >= options_.lost_after_scans) {
      status_ = LocalisationStatus::kLost;
      ++stats_.lost_episodes;
    }
  } else if (match.good) {  // lost: a relocalised (or the dead-reckoned) pose that matches
    T_global_base_ = match.T_global_base;
    if (confirming_ == 0) confirming_ = std::max(1, options_.confirm_scans);
    if (--confirming_ == 0) {
      Accept(match);
      ++stats_.relocalisations;
    }
  } else if (!map_.submaps.empty()) {
    if (confirming_ > 0) ++stats_.relocalisations_dropped;  // it stopped matching: a false one
    confirming_ = 0;
    match = Relocalise(filtered.points_sensor);
    if (match.good) {
      result.relocalised = true;
      has_pose_ = true;
      T_global_base_ = match.T_global_base;
      confirming_ = options_.confirm_scans;
      if (confirming_ == 0) {
        Accept(match);
        ++stats_.relocalisations;
      }
    }
  }
  if (T_odom_base.has_value()) {
    has_odometry_ = true;
    last_T_odom_base_ = *T_odom_base;
  }
  result.status = status_;
  result.T_global_base = T_global_base_;
  result.score = match.score;
  result.submap_id = match.submap_id;
  return result;
}

}  // namespace wsdf
