// wsdf-synth-recording: an RS-16 capture and a CAN log synthesised from a CARMEN log (see
// tools/synth/README.md).
#include <iomanip>
#include <iostream>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // GCC 12 flags CLI11's own string code.
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "daemon/version/build_info.h"
#include "tools/synth/recording_synthesis.h"

int main(int argc, char** argv) {
  wsdf::synth::SynthesisRequest request;
  request.can_map = "config/can/example.yaml";
  std::string model = "rs16";
  CLI::App app{"Synthesise an RS-16 pcap and a candump log of IMU and wheel frames from a CARMEN log"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-synth-recording"));
  app.add_option("LOG", request.carmen_log, "CARMEN log (plain or gzip)")->required();
  app.add_option("--pcap", request.pcap, "output RS-16 capture")->required();
  app.add_option("--candump", request.candump, "output candump log")->required();
  app.add_option("--can-map", request.can_map, "CAN configuration")->capture_default_str();
  app.add_option("--model", model, "LiDAR model (only rs16)")->capture_default_str();
  app.add_option("--rpm", request.lidar.rpm, "motor speed: 300, 600 or 1200")->capture_default_str();
  app.add_option("--first-scan", request.first_scan, "skip the first N scans")->capture_default_str();
  app.add_option("--max-scans", request.max_scans, "then use at most N scans (0 = all)")
      ->capture_default_str();
  app.add_option("--mount-height", request.lidar.world.mount_height_m, "LiDAR height above the floor, m")
      ->capture_default_str();
  app.add_option("--ceiling-height", request.lidar.world.ceiling_height_m, "ceiling height, m")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (model != "rs16") {
    std::cerr << "wsdf-synth-recording: unsupported model '" << model << "' (only rs16)\n";
    return 2;
  }
  wsdf::synth::SynthesisReport report;
  std::string error;
  if (!wsdf::synth::SynthesiseRecording(request, &report, &error)) {
    std::cerr << "wsdf-synth-recording: " << error << "\n";
    return 1;
  }
  std::cout << "scans " << report.scans_used << ", rotations " << report.lidar.rotations << ", MSOP "
            << report.lidar.msop_packets << ", DIFOP " << report.lidar.difop_packets << ", IMU frames "
            << report.can.imu_frames << ", wheel frames " << report.can.wheel_frames
            << ", saturated CAN frames " << report.can.saturated_frames << "\n";
  if (report.can.saturated_frames > 0) {
    std::cout << "saturated samples (clipped at the signal's range, first at " << std::fixed
              << std::setprecision(6) << wsdf::ToSeconds(report.can.first_saturated_stamp) << " s):";
    for (const auto& [signal, count] : report.can.saturated_samples)
      std::cout << " " << signal << " " << count;
    std::cout << "\n";
  }
  return 0;
}
