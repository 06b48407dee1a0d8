#include "core/evaluation/relations_metric.h"

#include <cassert>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace wsdf {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Per-relation errors of one subset, summarised at the end.
struct ErrorSamples {
  std::size_t unmatched = 0;
  std::vector<double> translation_m, rotation_deg, translation_sq_m2, rotation_sq_deg2;

  void Add(double translation_error_m, double rotation_error_deg) {
    translation_m.push_back(translation_error_m);
    rotation_deg.push_back(rotation_error_deg);
    translation_sq_m2.push_back(translation_error_m * translation_error_m);
    rotation_sq_deg2.push_back(rotation_error_deg * rotation_error_deg);
  }
  RelationErrors Summarize() const {
    RelationErrors errors;
    errors.matched = translation_m.size();
    errors.unmatched = unmatched;
    errors.translation_m = wsdf::Summarize(translation_m);
    errors.rotation_deg = wsdf::Summarize(rotation_deg);
    errors.translation_sq_m2 = wsdf::Summarize(translation_sq_m2);
    errors.rotation_sq_deg2 = wsdf::Summarize(rotation_sq_deg2);
    return errors;
  }
};

// The estimated relative pose for `relation`, if both endpoints have an estimated pose.
std::optional<Pose2D> EstimatedRelation(const Relation& relation, const TrajectoryIndex& estimate,
                                        double max_time_difference_s) {
  const std::optional<std::size_t> first = estimate.FindNearest(relation.t1_s, max_time_difference_s);
  const std::optional<std::size_t> second = estimate.FindNearest(relation.t2_s, max_time_difference_s);
  if (!first || !second) return std::nullopt;
  return estimate[*first].pose.inverse() * estimate[*second].pose;
}

}  // namespace

std::string RelationsMetricOptions::Validate() const {
  if (!(max_time_difference_s >= 0.0) || !std::isfinite(max_time_difference_s)) {
    return "max_time_difference_s must be finite and non-negative";
  }
  if (!(long_relation_threshold_s >= 0.0) || !std::isfinite(long_relation_threshold_s)) {
    return "long_relation_threshold_s must be finite and non-negative";
  }
  return {};
}

RelationsMetricResult ComputeRelationsMetric(std::span<const Relation> relations,
                                             const TrajectoryIndex& estimate,
                                             const RelationsMetricOptions& options) {
  assert(options.Validate().empty());
  ErrorSamples all, long_relations;
  for (const Relation& relation : relations) {
    const bool is_long = std::abs(relation.t2_s - relation.t1_s) > options.long_relation_threshold_s;
    const std::optional<Pose2D> T_1_2 = EstimatedRelation(relation, estimate, options.max_time_difference_s);
    if (!T_1_2) {
      ++all.unmatched;
      if (is_long) ++long_relations.unmatched;
      continue;
    }
    const double translation_error_m = (T_1_2->translation() - relation.T_1_2.translation()).norm();
    const double rotation_error_deg =
        std::abs(NormalizeAngle(T_1_2->yaw() - relation.T_1_2.yaw())) * kRadToDeg;
    all.Add(translation_error_m, rotation_error_deg);
    if (is_long) long_relations.Add(translation_error_m, rotation_error_deg);
  }
  return RelationsMetricResult{all.Summarize(), long_relations.Summarize()};
}

}  // namespace wsdf
