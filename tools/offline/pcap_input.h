#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/front_end/front_end.h"
#include "daemon/config/daemon_config.h"
#include "daemon/runtime/sensor_to_scan.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "drivers/robosense/robosense_driver.h"

namespace wsdf {

/// wsdf-offline's RoboSense input: a capture and, optionally, a candump log of the robot's CAN bus.
struct PcapInputRequest {
  std::filesystem::path pcap{};     ///< RoboSense capture (pcap/pcapng); empty = not this input.
  std::filesystem::path candump{};  ///< candump log with the IMU + wheel frames; empty = LiDAR only.
  /// The daemon's configuration (lidar, projection, can, front_end sections), so that the capture is turned
  /// into scans exactly as wsdf-slamd would; empty = the built-in defaults of config/wsdf-slamd.yaml.
  std::filesystem::path daemon_config{};
  /// CAN configuration (config/can/*.yaml); overrides the daemon configuration's can.config_file.
  std::filesystem::path can_map{};
  /// LiDAR model (rs16, helios16p); overrides the daemon configuration's lidar.model when not empty.
  std::string lidar_model{};

  bool enabled() const { return !pcap.empty(); }
};

/// What the pcap input read and made.
struct PcapInputReport {
  robosense::RoboSenseDriverStats lidar;
  runtime::SensorToScanStats sensor_to_scan;
  std::uint64_t can_frames_read = 0;
  std::uint64_t candump_errors = 0;      ///< Malformed candump lines, skipped.
  std::uint64_t lidar_out_of_order = 0;  ///< Frames dropped by the time-ordering stage.
  std::uint64_t can_out_of_order = 0;    ///< CAN frames dropped by the time-ordering stage.
  std::uint64_t pcap_malformed = 0;      ///< Capture records that were not Ethernet/IP/UDP.
};

/// The configuration a request resolves to: the daemon's (file or defaults), with `can_map` applied.
/// nullopt with `*error` when a file cannot be loaded, or a candump log is given without a CAN map.
std::optional<DaemonConfig> ResolvePcapInputConfig(const PcapInputRequest& request, std::string* error);

/// Decodes the capture through RoboSenseDriver, merges the candump frames in time order, passes the frames
/// through the daemon's time-ordering stage and both through its sensor-to-scan stage (runtime::SensorToScan,
/// the class the daemon's pipeline uses), and returns the scans as a log the offline runner takes: scan
/// stamps at the frames' last points (the driver's clock: the pcap record times under lidar.time_source
/// host), odometry pose = T_odom_base where the CAN odometry covers the scan. nullopt with `*error` for
/// unreadable or malformed input (missing files, not a capture, no scan at all).
std::optional<carmen::CarmenLog> ReadPcapInput(const PcapInputRequest& request, const DaemonConfig& config,
                                               PcapInputReport* report, std::string* error);

/// ReadPcapInput for wsdf-offline: prints DescribePcapInput() to stdout, throws std::runtime_error with the
/// error.
carmen::CarmenLog ReadPcapInputOrThrow(const PcapInputRequest& request, const DaemonConfig& config);

/// One line for wsdf-offline's summary: frames, scans, drops and odometry coverage.
std::string DescribePcapInput(const PcapInputReport& report);

}  // namespace wsdf
