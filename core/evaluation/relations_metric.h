#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "core/evaluation/relation.h"
#include "core/evaluation/summary_statistics.h"
#include "core/evaluation/trajectory_index.h"

namespace wsdf {

/// Options of ComputeRelationsMetric.
struct RelationsMetricOptions {
  /// A relation endpoint is matched to the estimated pose with the nearest stamp if that stamp is at most
  /// this far away, seconds. Our trajectories have one pose per scan at its ipc_timestamp, so a small
  /// tolerance suffices; unmatched relations are counted, never filled in.
  double max_time_difference_s = 0.01;
  /// Relations with |t2 - t1| above this are also reported separately as "long", seconds.
  double long_relation_threshold_s = 20.0;

  /// Empty when valid, else what is wrong.
  std::string Validate() const;
};

/// Errors over one set of relations (all, or the long ones). Value type.
struct RelationErrors {
  std::size_t matched = 0;              ///< Relations with both endpoints matched (the statistics' count).
  std::size_t unmatched = 0;            ///< Relations with an endpoint without an estimated pose.
  SummaryStatistics translation_m;      ///< |t_est - t_gt| (2D translation difference), metres.
  SummaryStatistics rotation_deg;       ///< |wrap(yaw_est - yaw_gt)|, degrees.
  SummaryStatistics translation_sq_m2;  ///< Squared translational error, m².
  SummaryStatistics rotation_sq_deg2;   ///< Squared rotational error, deg².
};

/// Result of the relations metric. Value type.
struct RelationsMetricResult {
  RelationErrors all;
  RelationErrors long_relations;  ///< |t2 - t1| > long_relation_threshold_s.
};

/// The relations metric of Kümmerle et al. 2009 ("On measuring the accuracy of SLAM algorithms"): for
/// each relation, the estimated relative pose inv(T_world_1) · T_world_2 from `estimate` is compared with
/// the ground-truth T_1_2, component-wise (translation difference, wrapped yaw difference), as the
/// Freiburg metricEvaluator does. Invalid options are a programmer error (asserted). Pure function.
RelationsMetricResult ComputeRelationsMetric(std::span<const Relation> relations,
                                             const TrajectoryIndex& estimate,
                                             const RelationsMetricOptions& options);

}  // namespace wsdf
