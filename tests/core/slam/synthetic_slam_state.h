#pragma once

#include <random>

#include "core/slam/slam_state.h"
#include "core/slam/slam_system.h"
#include "tests/core/synthetic_world.h"

namespace wsdf::testing {

/// The options of the synthetic SLAM runs: small submaps (20 scans) so that one lap makes several.
inline SlamSystemOptions SyntheticSlamOptions(FrontEndKind kind) {
  SlamSystemOptions options;
  options.front_end.kind = kind;
  options.default_scans_per_submap = 20;
  options.default_submap_min_path_length_m = 0.0;  // the small world: scans alone cut its submaps
  options.back_end.optimize_every_n_nodes = 10;
  options.back_end.min_loop_node_separation = 20;
  options.back_end.loop_closure.window_x_m = 1.0;
  options.back_end.loop_closure.window_y_m = 1.0;
  options.back_end.loop_closure.window_yaw_rad = 0.2;
  return options;
}

/// The true pose of scan i of the synthetic lap: a circle of radius 2.5 m round the pillar of the room.
inline Pose2D SyntheticLapPose(int i) { return Pose2D(2.5, -1.5, 0.0) * Pose2D(0.1 * i, 0.0, 0.04 * i); }

/// One lap (`scans` scans, 0.1 s apart) of SLAM in SyntheticWorld::Room() with slightly noisy ranges, and
/// the state it leaves. Deterministic. The map's global frame is the room's frame moved by the first pose
/// (the first scan is at the origin of the map).
inline SlamState MakeSyntheticSlamState(FrontEndKind kind, int scans = 100) {
  const auto world = SyntheticWorld::Room();
  SlamSystem slam(SyntheticSlamOptions(kind));
  std::mt19937 rng(7);
  std::normal_distribution<float> range_noise(0.0f, 0.01f);
  for (int i = 0; i < scans; ++i) {
    LaserScan scan = world.Scan(SyntheticLapPose(i), 360);
    for (float& r : scan.ranges_m) r += range_noise(rng);
    scan.stamp = SensorTimeFromSeconds(10.0 + 0.1 * i);
    slam.AddScan(scan, SyntheticLapPose(0).inverse() * SyntheticLapPose(i));
    slam.DoBackEndWork();
  }
  slam.Finish();
  return slam.ExportState();
}

}  // namespace wsdf::testing
