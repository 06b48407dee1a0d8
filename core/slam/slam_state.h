#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/back_end/pose_graph_2d.h"
#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/front_end/front_end.h"
#include "core/submaps/submap.h"

namespace wsdf {

/// One word of a submap's bag-of-words vector.
struct BowWord {
  std::uint32_t word_id = 0;
  double weight = 0.0;
};

/// What relocalisation by appearance (core/relocalisation/) extracted from a submap, kept with the map so
/// that a loaded map need not render and describe every submap again: the keypoints (metres, in the submap's
/// grid frame) with their 32-byte ORB descriptors, and the bag-of-words vector of those descriptors in the
/// state's vocabulary (sorted by word id, weights L1-normalised). Empty when the map was saved without a
/// vocabulary.
struct SlamStateSubmapDescription {
  std::vector<Eigen::Vector2d> keypoints_m;
  std::vector<std::array<std::uint8_t, 32>> descriptors;
  std::vector<BowWord> bow;

  bool empty() const { return descriptors.empty() && bow.empty(); }
};

/// A frozen submap of a saved map with its optimised global pose.
struct SlamStateSubmap {
  std::shared_ptr<const Submap> submap;    ///< Cells in the submap's grid (front-end local) frame.
  Pose2D T_global_submap;                  ///< Optimised pose of the submap node (its first scan).
  SlamStateSubmapDescription description;  ///< For relocalisation; see SlamState::vocabulary_id.

  /// Pose of the grid frame the submap's cells are stored in.
  Pose2D T_global_grid() const { return T_global_submap * submap->T_local_submap().inverse(); }
};

/// A scan node of the saved pose graph (also the saved trajectory: one pose per inserted scan).
struct SlamStateNode {
  SensorTime stamp{};
  Pose2D T_global_base;  ///< Optimised.
  Pose2D T_local_base;   ///< The front-end's estimate.
};

/// Everything a finished SLAM run leaves behind that a later run needs: the options that shaped the map, the
/// frozen submaps, the pose graph and the correction of the front-end's frame. Produced by
/// SlamSystem::ExportState() after Finish(); saved and loaded by daemon/state/; tracked against by
/// Localiser. Value type (the submaps are shared and immutable); thread-compatible.
struct SlamState {
  /// The front-end that built the map. Only what shapes the map is saved (MapShapeDifference lists it); a
  /// loaded state has the loader's base options with the saved map shape applied.
  FrontEndOptions front_end;
  std::vector<SlamStateSubmap> submaps;  ///< By id: submaps[i].submap->id() == i.
  std::vector<SlamStateNode> nodes;      ///< In insertion order; node i is pose-graph scan node i.
  /// Pose-graph constraints; scan ids index `nodes`, submap ids index `submaps`.
  std::vector<PoseGraphConstraint> constraints;
  Pose2D T_global_local;
  /// The vocabulary (Vocabulary::Id()) and the feature options (SubmapFeatureOptions::Id()) the submaps'
  /// descriptions were made with; both empty when the submaps are not described.
  std::string vocabulary_id;
  std::string features_id;
};

/// The first map-shaping option that differs between `a` and `b` ("front_end.kind: wsdf-lm vs hector-gn"),
/// or empty when a map built with one can be used with the other: the matcher kind, its pyramid (levels,
/// resolution, map parameters), the submap size and grid, and the sensor mount.
std::string MapShapeDifference(const FrontEndOptions& a, const FrontEndOptions& b);

/// `base` with the map-shaping options of `map` (what a loaded map imposes on the configured options).
FrontEndOptions WithMapShape(const FrontEndOptions& base, const FrontEndOptions& map);

}  // namespace wsdf
