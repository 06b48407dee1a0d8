// wsdf-carmen2tum: extracts a CARMEN log's logged poses (the reference of the corrected logs) or its raw
// odometry as a TUM trajectory, one line per scan, stamp = ipc_timestamp.
//   wsdf-carmen2tum LOG --pose {logged,odometry} --out OUT.tum [--odometry auto|laser|odom|none]
// Exit status: 0 on success, 1 on bad input, CLI11's codes for bad arguments.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

// GCC 12 at -O2 reports a false "potential null pointer dereference" inside CLI11's own
// CLI::detail::split (libstdc++ string move during vector growth); silence it for that header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "daemon/files/tum_trajectory_file.h"
#include "daemon/version/build_info.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "drivers/carmen/carmen_trajectory.h"

namespace {

enum class PoseKind { kLogged, kOdometry };

const char* SourceName(wsdf::carmen::CarmenLog::OdometrySource source) {
  switch (source) {
    case wsdf::carmen::CarmenLog::OdometrySource::kLaserMessage:
      return "laser message";
    case wsdf::carmen::CarmenLog::OdometrySource::kOdomMessages:
      return "ODOM increments";
    case wsdf::carmen::CarmenLog::OdometrySource::kNone:
      break;
  }
  return "none";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Writes the logged poses or the raw odometry of a CARMEN log (plain or .gz) as a TUM trajectory."};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-carmen2tum"));
  std::string log_path, out_path, pose_name, odometry_name = "auto";
  wsdf::carmen::CarmenReaderOptions options;
  app.add_option("log", log_path, "CARMEN log")->required();
  app.add_option("--pose", pose_name, "logged or odometry")
      ->check(CLI::IsMember({"logged", "odometry"}))
      ->required();
  app.add_option("--out", out_path, "Output TUM file")->required();
  app.add_option("--odometry", odometry_name, "Odometry source: auto, laser, odom or none")
      ->check(CLI::IsMember({"auto", "laser", "odom", "none"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const PoseKind pose = pose_name == "logged" ? PoseKind::kLogged : PoseKind::kOdometry;
  options.odometry = wsdf::carmen::ParseCarmenOdometryMode(odometry_name).value_or(options.odometry);

  try {
    const wsdf::carmen::CarmenLog log = wsdf::carmen::ReadCarmenLog(log_path, options);
    std::size_t without_odometry = 0;
    const std::vector<wsdf::StampedPose2D> trajectory =
        pose == PoseKind::kLogged ? wsdf::carmen::LoggedTrajectory(log)
                                  : wsdf::carmen::OdometryTrajectory(log, &without_odometry);
    if (trajectory.empty()) {
      std::fprintf(stderr, "wsdf-carmen2tum: %s: no %s poses (%zu scans, odometry source: %s)\n",
                   log_path.c_str(), pose == PoseKind::kLogged ? "logged" : "odometry", log.scans.size(),
                   SourceName(log.odometry_source));
      return 1;
    }
    std::string error;
    if (!wsdf::WriteTumTrajectory(out_path, trajectory, &error)) {
      std::fprintf(stderr, "wsdf-carmen2tum: %s: %s\n", out_path.c_str(), error.c_str());
      return 1;
    }
    std::fprintf(stderr,
                 "wsdf-carmen2tum: %zu scans, %zu poses written (%zu without odometry; odometry: %s; "
                 "%zu lines, %zu skipped, %zu ODOM (%zu re-anchoring), %zu non-monotonic stamps)\n",
                 log.scans.size(), trajectory.size(), without_odometry, SourceName(log.odometry_source),
                 log.lines, log.skipped_lines, log.odom_messages, log.reanchored_odom_messages,
                 log.non_monotonic_stamps);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wsdf-carmen2tum: %s\n", e.what());
    return 1;
  }
}
