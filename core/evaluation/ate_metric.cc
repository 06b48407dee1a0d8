#include "core/evaluation/ate_metric.h"

#include <cassert>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "core/common/se2_alignment.h"

namespace wsdf {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct MatchedPair {
  Pose2D estimate;
  Pose2D reference;
};

Pose2D Align(const std::vector<MatchedPair>& pairs, AteAlignment alignment) {
  if (alignment == AteAlignment::kFirstPose)
    return pairs.front().reference * pairs.front().estimate.inverse();
  std::vector<Eigen::Vector2d> estimate_points, reference_points;
  estimate_points.reserve(pairs.size());
  reference_points.reserve(pairs.size());
  for (const MatchedPair& pair : pairs) {
    estimate_points.push_back(pair.estimate.translation());
    reference_points.push_back(pair.reference.translation());
  }
  return AlignPointSets(estimate_points, reference_points);
}

}  // namespace

std::string AteOptions::Validate() const {
  if (!(max_time_difference_s >= 0.0) || !std::isfinite(max_time_difference_s)) {
    return "max_time_difference_s must be finite and non-negative";
  }
  return {};
}

AteResult ComputeAte(std::span<const StampedPose2D> estimate, const TrajectoryIndex& reference,
                     const AteOptions& options) {
  assert(options.Validate().empty());
  AteResult result;
  std::vector<MatchedPair> pairs;
  for (const StampedPose2D& pose : estimate) {
    const std::optional<std::size_t> match =
        reference.FindNearest(pose.stamp_s, options.max_time_difference_s);
    if (match) {
      pairs.push_back({pose.pose, reference[*match].pose});
    } else {
      ++result.unmatched;
    }
  }
  result.matched = pairs.size();
  if (pairs.empty()) {
    result.error = "no estimated pose has a reference pose within " +
                   std::to_string(options.max_time_difference_s) + " s";
    return result;
  }
  result.T_reference_estimate = Align(pairs, options.alignment);
  std::vector<double> translation_errors_m, rotation_errors_deg;
  for (const MatchedPair& pair : pairs) {
    const Pose2D aligned = result.T_reference_estimate * pair.estimate;
    translation_errors_m.push_back((pair.reference.translation() - aligned.translation()).norm());
    rotation_errors_deg.push_back(std::abs(NormalizeAngle(pair.reference.yaw() - aligned.yaw())) * kRadToDeg);
  }
  result.translation_m = Summarize(translation_errors_m);
  result.rotation_deg = Summarize(rotation_errors_deg);
  return result;
}

}  // namespace wsdf
