// wsdf-retime-tum: maps the host-clock stamps of a trajectory recorded during a wsdf-replay run to the
// recording's clock, through the replay's --time-map, so it can be scored against the recording's reference.
#include <iostream>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // GCC 12 flags CLI11's own string code.
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "daemon/files/text_file_error.h"
#include "daemon/files/tum_trajectory_file.h"
#include "tools/replay/replay_time_map.h"
#include "daemon/version/build_info.h"

int main(int argc, char** argv) {
  std::string map_path, in_path, out_path;
  CLI::App app{"Map a trajectory's host-clock stamps to log time through a wsdf-replay time map"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-retime-tum"));
  app.add_option("TRAJECTORY", in_path, "TUM trajectory stamped with host CLOCK_REALTIME")->required();
  app.add_option("--time-map", map_path, "the replay's --time-map file")->required();
  app.add_option("--out", out_path, "output TUM trajectory, stamped in log time")->required();
  CLI11_PARSE(app, argc, argv);
  std::string error;
  const std::optional<wsdf::replay::ReplayTimeMap> map = wsdf::replay::ReplayTimeMap::Read(map_path, &error);
  if (!map) {
    std::cerr << "wsdf-retime-tum: " << error << "\n";
    return 1;
  }
  std::vector<wsdf::StampedPose2D> poses;
  try {
    poses = wsdf::ReadTumTrajectory(in_path);
  } catch (const wsdf::TextFileError& e) {
    std::cerr << "wsdf-retime-tum: " << e.what() << "\n";
    return 1;
  }
  for (wsdf::StampedPose2D& pose : poses) pose.stamp_s = map->HostToLogSeconds(pose.stamp_s);
  if (!wsdf::WriteTumTrajectory(out_path, poses, &error)) {
    std::cerr << "wsdf-retime-tum: " << error << "\n";
    return 1;
  }
  std::cout << "retimed " << poses.size() << " poses\n";
  return 0;
}
