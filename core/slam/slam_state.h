#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/back_end/pose_graph_2d.h"
#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/front_end/front_end.h"
#include "core/submaps/submap.h"

namespace wsdf {

/// One word of a submap's bag-of-words vector (filled by core/relocalisation/ once it exists; empty today).
struct BowWord {
  std::uint32_t word_id = 0;
  float weight = 0.0f;
};

/// A frozen submap of a saved map with its optimised global pose.
struct SlamStateSubmap {
  std::shared_ptr<const Submap> submap;  ///< Cells in the submap's grid (front-end local) frame.
  Pose2D T_global_submap;                ///< Optimised pose of the submap node (its first scan).
  std::vector<BowWord> bow;              ///< Bag-of-words vector; empty until the vocabulary exists.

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
  /// Which vocabulary the BoW vectors refer to; empty until core/relocalisation/ provides one.
  std::string vocabulary_id;
};

/// The first map-shaping option that differs between `a` and `b` ("front_end.kind: wsdf-lm vs hector-gn"),
/// or empty when a map built with one can be used with the other: the matcher kind, its pyramid (levels,
/// resolution, map parameters), the submap size and grid, and the sensor mount.
std::string MapShapeDifference(const FrontEndOptions& a, const FrontEndOptions& b);

/// `base` with the map-shaping options of `map` (what a loaded map imposes on the configured options).
FrontEndOptions WithMapShape(const FrontEndOptions& base, const FrontEndOptions& map);

}  // namespace wsdf
