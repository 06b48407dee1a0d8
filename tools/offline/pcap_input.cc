#include "tools/offline/pcap_input.h"

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "daemon/config/can_config_loader.h"
#include "daemon/config/daemon_config_loader.h"
#include "daemon/runtime/time_ordering_stage.h"
#include "drivers/can/candump_log_reader.h"
#include "drivers/robosense/pcap_packet_source.h"
#include "drivers/robosense/robosense_angle_file.h"

namespace wsdf {
namespace {

std::string FirstError(const std::vector<std::string>& errors, const std::string& fallback) {
  return errors.empty() ? fallback : errors.front();
}

/// The merge of the two streams into the daemon's stages, as the pipeline's front-end thread runs them.
class PcapInputMerger {
 public:
  PcapInputMerger(const DaemonConfig& config, can::CandumpLogReader* candump, PcapInputReport* report,
                  carmen::CarmenLog* log)
      : sensor_to_scan_(config.projection, candump != nullptr ? &config.can.can : nullptr),
        candump_(candump),
        report_(report),
        log_(log) {
    if (candump_ != nullptr) next_can_ = candump_->Next();
  }

  /// Feeds every CAN frame stamped at or before `limit` (all of them when nullopt): called with each LiDAR
  /// packet's receive time, it gives the stages what the daemon would have received by then.
  void FeedCanUpTo(std::optional<SensorTime> limit) {
    while (next_can_ && (!limit || next_can_->frame.stamp <= *limit)) FeedNextCan();
  }

  void OnFrame(const LidarFrame& frame) {
    if (!lidar_order_.Accept(frame.stamp)) return;
    // As the daemon's front-end thread (OdometryWaitBuffer): a frame is projected once the odometry
    // covers its last point, or when the CAN log has ended.
    const SensorTime needed = sensor_to_scan_.OdometryNeededUntil(frame);
    while (next_can_ && !sensor_to_scan_.OdometryCovers(needed)) FeedNextCan();
    if (!sensor_to_scan_.AddLidarFrame(frame, &projected_)) return;
    carmen::CarmenScan scan;
    scan.scan = projected_.scan;
    scan.ipc_timestamp_s = ToSeconds(projected_.scan.stamp);
    scan.odometry_pose = projected_.T_odom_base;
    log_->scans.push_back(std::move(scan));
  }

  void FeedNextCan() {
    ++report_->can_frames_read;
    // A log's frames of different messages may share a stamp (the daemon's receive stamps never do):
    // only a stamp older than the newest is out of order here.
    if (newest_can_ && next_can_->frame.stamp < *newest_can_) {
      ++report_->can_out_of_order;
    } else {
      newest_can_ = next_can_->frame.stamp;
      sensor_to_scan_.AddCanFrame(next_can_->frame);
    }
    next_can_ = candump_->Next();
  }

  void Finish() {
    FeedCanUpTo(std::nullopt);
    report_->sensor_to_scan = sensor_to_scan_.stats();
    report_->lidar_out_of_order = lidar_order_.stats().out_of_order + lidar_order_.stats().duplicates;
    if (candump_ != nullptr) report_->candump_errors = candump_->stats().errors;
  }

 private:
  runtime::SensorToScan sensor_to_scan_;
  runtime::TimeOrderingStage lidar_order_;
  std::optional<SensorTime> newest_can_;
  runtime::ProjectedScan projected_;
  can::CandumpLogReader* candump_;
  std::optional<can::CandumpRecord> next_can_;
  PcapInputReport* report_;
  carmen::CarmenLog* log_;
};

}  // namespace

std::optional<DaemonConfig> ResolvePcapInputConfig(const PcapInputRequest& request, std::string* error) {
  std::vector<std::string> errors;
  DaemonConfig config;
  if (!request.daemon_config.empty()) {
    std::optional<DaemonConfig> loaded = LoadDaemonConfig(request.daemon_config, &errors);
    if (!loaded) {
      *error = FirstError(errors, "cannot load " + request.daemon_config.string());
      return std::nullopt;
    }
    config = std::move(*loaded);
  } else {
    config.can.enabled = false;  // The built-in defaults name no loaded CAN map.
  }
  if (!request.can_map.empty()) {
    std::optional<CanConfig> can = LoadCanConfig(request.can_map, &errors);
    if (!can) {
      *error = FirstError(errors, "cannot load " + request.can_map.string());
      return std::nullopt;
    }
    config.can.can = std::move(*can);
    config.can.enabled = true;
  }
  if (!request.candump.empty() && !config.can.enabled) {
    *error = "a candump log needs a CAN map: --can-map FILE, or a --daemon-config with can.enabled";
    return std::nullopt;
  }
  if (request.candump.empty()) config.can.enabled = false;  // No CAN data: LiDAR only, as the daemon.
  if (!request.lidar_model.empty()) {
    const std::optional<robosense::RoboSenseModel> model = robosense::ParseModelName(request.lidar_model);
    if (!model) {
      *error = "unknown LiDAR model '" + request.lidar_model + "' (rs16 or helios16p)";
      return std::nullopt;
    }
    config.lidar.model = *model;
  }
  return config;
}

std::optional<carmen::CarmenLog> ReadPcapInput(const PcapInputRequest& request, const DaemonConfig& config,
                                               PcapInputReport* report, std::string* error) {
  std::optional<robosense::RoboSenseCalibration> calibration;
  if (!config.lidar.calibration_file.empty()) {
    robosense::AngleFileResult file = robosense::LoadAngleFile(config.lidar.calibration_file);
    if (!file.calibration) {
      *error = "lidar.calibration_file: " + file.error;
      return std::nullopt;
    }
    calibration = file.calibration;
  }
  std::unique_ptr<can::CandumpLogReader> candump;
  if (config.can.enabled) {
    candump = can::CandumpLogReader::Open(request.candump, error);
    if (!candump) return std::nullopt;
  }
  PcapSourceOptions source_options;
  source_options.ports = {config.lidar.msop_port, config.lidar.difop_port};
  source_options.rate = 0.0;
  std::unique_ptr<PcapPacketSource> source =
      PcapPacketSource::Open(request.pcap.string(), source_options, error);
  if (!source) return std::nullopt;

  carmen::CarmenLog log;
  PcapInputMerger merger(config, candump.get(), report, &log);
  robosense::RoboSenseDriver driver(
      config.lidar, [&](LidarFrame&& frame) { merger.OnFrame(frame); }, calibration);
  const std::string read_error =
      source->Run([&](SensorTime t, std::uint16_t port, std::span<const std::uint8_t> payload) {
        merger.FeedCanUpTo(t);  // What the daemon has received by then.
        driver.OnPacket(port, payload, t);
      });
  driver.Flush();
  merger.Finish();
  report->lidar = driver.stats();
  report->pcap_malformed = source->stats().malformed;
  if (!read_error.empty()) {
    *error = request.pcap.string() + ": " + read_error;
    return std::nullopt;
  }
  if (log.scans.empty()) {
    *error = request.pcap.string() + ": no scan (" + std::to_string(report->lidar.frames) +
             " LiDAR frames, " + std::to_string(report->lidar.msop_packets) + " MSOP packets)";
    return std::nullopt;
  }
  log.odometry_source =
      candump ? carmen::CarmenLog::OdometrySource::kLaserMessage : carmen::CarmenLog::OdometrySource::kNone;
  return log;
}

carmen::CarmenLog ReadPcapInputOrThrow(const PcapInputRequest& request, const DaemonConfig& config) {
  PcapInputReport report;
  std::string error;
  std::optional<carmen::CarmenLog> log = ReadPcapInput(request, config, &report, &error);
  std::printf("%s\n", DescribePcapInput(report).c_str());
  if (!log) throw std::runtime_error(error);
  return std::move(*log);
}

std::string DescribePcapInput(const PcapInputReport& r) {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "pcap input        %llu MSOP, %llu DIFOP packets -> %llu frames -> %llu scans (sparse %llu, "
      "out of order %llu); CAN %llu frames (out of order %llu, malformed lines %llu), scans "
      "without odometry %llu, de-skewed %llu",
      static_cast<unsigned long long>(r.lidar.msop_packets),
      static_cast<unsigned long long>(r.lidar.difop_packets), static_cast<unsigned long long>(r.lidar.frames),
      static_cast<unsigned long long>(r.sensor_to_scan.scans),
      static_cast<unsigned long long>(r.sensor_to_scan.sparse_frames),
      static_cast<unsigned long long>(r.lidar_out_of_order),
      static_cast<unsigned long long>(r.can_frames_read), static_cast<unsigned long long>(r.can_out_of_order),
      static_cast<unsigned long long>(r.candump_errors),
      static_cast<unsigned long long>(r.sensor_to_scan.scans_without_odometry),
      static_cast<unsigned long long>(r.sensor_to_scan.deskewed_scans));
  return line;
}

}  // namespace wsdf
