#include "core/submaps/active_submaps.h"

#include <cassert>
#include <utility>

namespace wsdf {

std::string SubmapOptions::Validate() const {
  if (scans_per_submap < 0) return "submaps.scans_per_submap must be >= 0";
  if (scans_per_submap == 1) return "submaps.scans_per_submap must be 0 (off) or >= 2";
  if (!(min_path_length_m >= 0.0)) return "submaps.min_path_length_m must be >= 0";
  if (min_path_length_m > 0.0 && max_scans_per_submap < scans_per_submap)
    return "submaps.max_scans_per_submap must be >= scans_per_submap";
  if (!(max_path_length_m >= 0.0)) return "submaps.max_path_length_m must be >= 0";
  if (max_path_length_m > 0.0 && max_path_length_m < min_path_length_m)
    return "submaps.max_path_length_m must be >= min_path_length_m";
  if (min_scans_per_submap < 2) return "submaps.min_scans_per_submap must be >= 2";
  return grid.Validate();
}

ActiveSubmaps::ActiveSubmaps(const SubmapOptions& options, MatcherFactory make_matcher)
    : options_(options), make_matcher_(std::move(make_matcher)) {
  assert(options.enabled() && options.Validate().empty());
}

const ScanToMapMatcher* ActiveSubmaps::matching_map() const {
  return submaps_.empty() ? nullptr : &submaps_.front()->matcher();
}

const Submap* ActiveSubmaps::matching_submap() const {
  return submaps_.empty() ? nullptr : submaps_.front().get();
}

bool ActiveSubmaps::Holds(const Submap& submap, int divisor) const {
  const auto scans = [divisor](int n) { return static_cast<std::size_t>(n / divisor); };
  if (options_.max_path_length_m > 0.0 && submap.path_length_m() >= options_.max_path_length_m / divisor &&
      submap.num_scans() >= scans(options_.min_scans_per_submap))
    return true;
  if (submap.num_scans() < scans(options_.scans_per_submap)) return false;
  if (options_.min_path_length_m <= 0.0) return true;
  return submap.path_length_m() >= options_.min_path_length_m / divisor ||
         submap.num_scans() >= scans(options_.max_scans_per_submap);
}

SubmapInsertion ActiveSubmaps::Insert(std::span<const Eigen::Vector2d> points_sensor,
                                      std::span<const double> ranges_m, const Pose2D& T_local_sensor) {
  if (submaps_.empty() || (submaps_.size() == 1 && Holds(*submaps_.back(), 2))) {
    submaps_.push_back(std::make_shared<Submap>(next_id_++, T_local_sensor, make_matcher_(), options_.grid));
  }
  SubmapInsertion insertion;
  for (const std::shared_ptr<Submap>& submap : submaps_) {
    submap->Insert(points_sensor, ranges_m, T_local_sensor);
    insertion.submaps.push_back(submap);
  }
  if (Holds(*submaps_.front(), 1)) {
    submaps_.front()->Finish();
    insertion.finished = submaps_.front();
    submaps_.erase(submaps_.begin());
  }
  return insertion;
}

std::size_t ActiveSubmaps::MemoryBytes() const {
  std::size_t bytes = 0;
  for (const std::shared_ptr<Submap>& submap : submaps_) bytes += submap->MemoryBytes();
  return bytes;
}

}  // namespace wsdf
