// wsdf-carmen-drift: writes a variant of a CARMEN log whose odometry drifts (scale error, heading bias per
// metre, noise) and which misses some scans, for robustness tests on logs we do not have. The output is a
// plain FLASER log: first pose triple = the input's logged (reference) pose, second = the drifted odometry;
// read it with `--odometry-source laser`.
#include <cstdio>
#include <string>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // GCC 12 flags CLI11's own string code.
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "daemon/atomic_file_writer.h"
#include "daemon/files/overwritten_input.h"
#include "daemon/version/build_info.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "tools/carmen_drift/drift_carmen_log.h"
#include "tools/carmen_drift/odometry_drift.h"

namespace {

void AppendFlaser(const wsdf::carmen::CarmenScan& scan, const wsdf::Pose2D& odometry, std::string* out) {
  char buffer[160];
  *out += "FLASER " + std::to_string(scan.scan.ranges_m.size());
  for (const float r : scan.scan.ranges_m) {
    std::snprintf(buffer, sizeof(buffer), " %.3f", static_cast<double>(r));
    *out += buffer;
  }
  const wsdf::Pose2D& p = scan.logged_pose;
  std::snprintf(buffer, sizeof(buffer), " %.6f %.6f %.6f %.6f %.6f %.6f %.6f drift %.6f\n", p.x(), p.y(),
                p.yaw(), odometry.x(), odometry.y(), odometry.yaw(), scan.ipc_timestamp_s,
                scan.ipc_timestamp_s);
  *out += buffer;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wsdf-carmen-drift: a CARMEN log with drifting odometry and dropped scans"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-carmen-drift"));
  std::string input, output, odometry_mode = "auto";
  wsdf::OdometryDriftOptions options;
  app.add_option("LOG", input, "input CARMEN log (plain or gzip)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", output, "output CARMEN log (plain text)")->required();
  app.add_option("--odometry-source", odometry_mode, "odometry of the input: auto, laser, odom")
      ->check(CLI::IsMember({"auto", "laser", "odom"}));
  app.add_option("--scale-error", options.scale_error, "translation scale error, e.g. 0.03 for +3 %");
  app.add_option("--heading-bias", options.heading_bias_deg_per_m, "heading bias, degrees per metre driven");
  app.add_option("--noise-m", options.noise_m_per_m, "translation noise sigma per metre driven");
  app.add_option("--noise-deg", options.noise_deg_per_m, "yaw noise sigma per metre driven, degrees");
  app.add_option("--drop", options.drop_probability, "probability of dropping each scan");
  app.add_option("--seed", options.seed, "random seed");
  CLI11_PARSE(app, argc, argv);
  if (const wsdf::NamedInput log_input{"LOG", input}; wsdf::OverwrittenInput(output, {&log_input, 1})) {
    std::fprintf(stderr, "wsdf-carmen-drift: --out %s is the input log: refusing to overwrite it\n",
                 output.c_str());
    return 2;
  }
  if (const std::string error = options.Validate(); !error.empty()) {
    std::fprintf(stderr, "wsdf-carmen-drift: %s\n", error.c_str());
    return 2;
  }

  wsdf::carmen::CarmenLog log;
  try {
    wsdf::carmen::CarmenReaderOptions reader_options;
    reader_options.odometry = *wsdf::carmen::ParseCarmenOdometryMode(odometry_mode);
    log = wsdf::carmen::ReadCarmenLog(input, reader_options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wsdf-carmen-drift: %s\n", e.what());
    return 2;
  }
  const wsdf::DriftedCarmenLog drifted = wsdf::DriftCarmenLog(log, options);
  std::string text = "# wsdf-carmen-drift of " + input + "\n";
  for (const wsdf::carmen::CarmenScan& scan : drifted.log.scans)
    AppendFlaser(scan, *scan.odometry_pose, &text);
  std::string error;
  if (!wsdf::WriteFileAtomically(output, text, &error)) {
    std::fprintf(stderr, "wsdf-carmen-drift: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s: %zu of %zu scans (%zu dropped, %zu without odometry)\n", output.c_str(),
              drifted.log.scans.size(), log.scans.size(), drifted.dropped, drifted.without_odometry);
  return 0;
}
