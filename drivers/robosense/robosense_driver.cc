#include "drivers/robosense/robosense_driver.h"

#include <utility>

namespace wsdf::robosense {
namespace {

MsopDecoderSettings InitialSettings(const RoboSenseDriverOptions& options) {
  const RoboSenseModelConstants& constants = ModelConstants(options.model);
  MsopDecoderSettings settings;
  settings.dual_return = options.initial_return_mode == ReturnMode::kDual;
  settings.keep_second_return = options.keep_second_return;
  settings.distance_unit_m = options.distance_unit_m;
  settings.min_range_m = options.min_range_m > 0.0 ? options.min_range_m : constants.min_valid_range_m;
  settings.max_range_m = options.max_range_m > 0.0 ? options.max_range_m : constants.max_valid_range_m;
  return settings;
}

FrameAssemblerOptions AssemblerOptions(const RoboSenseDriverOptions& options) {
  FrameAssemblerOptions assembler;
  assembler.split_azimuth_deg = options.split_azimuth_deg;
  assembler.max_packet_azimuth_gap_deg = options.max_packet_azimuth_gap_deg;
  return assembler;
}

}  // namespace

std::string RoboSenseDriverOptions::Validate() const {
  if (msop_port == 0 || difop_port == 0) return "msop_port and difop_port must be non-zero";
  if (msop_port == difop_port) return "msop_port and difop_port must differ";
  if (!(min_range_m >= 0.0) || !(max_range_m >= 0.0)) return "min_range_m and max_range_m must be >= 0";
  if (max_range_m > 0.0 && !(max_range_m > min_range_m)) return "max_range_m must be > min_range_m";
  if (!(distance_unit_m >= 0.0 && distance_unit_m <= 0.1)) return "distance_unit_m must be in [0, 0.1]";
  FrameAssemblerOptions assembler = AssemblerOptions(*this);
  return assembler.Validate();
}

RoboSenseDriver::RoboSenseDriver(const RoboSenseDriverOptions& options, FrameCallback on_frame,
                                 std::optional<RoboSenseCalibration> file_calibration)
    : options_(options),
      calibration_from_file_(file_calibration.has_value()),
      msop_decoder_(options.model),
      difop_decoder_(options.model),
      assembler_(AssemblerOptions(options), std::move(on_frame)) {
  msop_decoder_.SetSettings(InitialSettings(options));
  if (file_calibration) msop_decoder_.SetCalibration(*file_calibration);
}

void RoboSenseDriver::OnPacket(std::uint16_t dst_port, std::span<const std::uint8_t> payload,
                               SensorTime recv_time) {
  if (dst_port == options_.msop_port) {
    OnMsop(payload, recv_time);
  } else if (dst_port == options_.difop_port) {
    OnDifop(payload);
  } else {
    ++stats_.unknown_port;
  }
}

void RoboSenseDriver::OnMsop(std::span<const std::uint8_t> payload, SensorTime recv_time) {
  const MsopError error = msop_decoder_.Decode(payload, &last_packet_);
  if (error != MsopError::kNone) {
    CountMsopError(error);
    return;
  }
  SensorTime stamp = recv_time - std::chrono::duration_cast<SensorDuration>(
                                     std::chrono::duration<double>(last_packet_.duration_s));
  if (on_packet_clock_ && last_packet_.sensor_stamp_valid) on_packet_clock_(stamp, last_packet_.sensor_stamp);
  if (options_.time_source == TimeSource::kPacket) {
    if (!last_packet_.sensor_stamp_valid) {
      ++stats_.msop_bad_timestamp;
      return;
    }
    stamp = last_packet_.sensor_stamp;
  }
  ++stats_.msop_packets;
  stats_.points += last_packet_.points.size();
  stats_.dropped_out_of_range += last_packet_.dropped_out_of_range;
  assembler_.AddPacket(last_packet_, stamp);
}

void RoboSenseDriver::CountMsopError(MsopError error) {
  switch (error) {
    case MsopError::kWrongLength:
      ++stats_.msop_wrong_length;
      break;
    case MsopError::kWrongHeader:
      ++stats_.msop_wrong_header;
      break;
    case MsopError::kBadBlockFlag:
      ++stats_.msop_bad_block_flag;
      break;
    case MsopError::kBadAzimuth:
      ++stats_.msop_bad_azimuth;
      break;
    case MsopError::kNone:
      break;
  }
}

void RoboSenseDriver::OnDifop(std::span<const std::uint8_t> payload) {
  RoboSenseDeviceInfo info;
  if (difop_decoder_.Decode(payload, &info) != DifopError::kNone) {
    ++stats_.difop_rejected;
    return;
  }
  ++stats_.difop_packets;
  ApplyDeviceInfo(info);
  device_info_ = std::move(info);
}

void RoboSenseDriver::ApplyDeviceInfo(const RoboSenseDeviceInfo& info) {
  MsopDecoderSettings settings = msop_decoder_.settings();
  settings.dual_return = info.return_mode == ReturnMode::kDual;
  if (info.motor_rpm > 0 && info.motor_rpm <= 3000) settings.motor_rpm = info.motor_rpm;
  if (options_.distance_unit_m <= 0.0) settings.distance_unit_m = info.distance_unit_m;
  msop_decoder_.SetSettings(settings);
  if (!info.calibration) {
    ++stats_.difop_without_calibration;
    return;
  }
  if (calibration_from_file_) return;
  const RoboSenseCalibration& current = msop_decoder_.calibration();
  if (current.vertical_deg != info.calibration->vertical_deg ||
      current.horizontal_cdeg != info.calibration->horizontal_cdeg) {
    msop_decoder_.SetCalibration(*info.calibration);
    ++stats_.calibration_updates;
  }
}

void RoboSenseDriver::Flush() { assembler_.Flush(); }

RoboSenseDriverStats RoboSenseDriver::stats() const {
  RoboSenseDriverStats stats = stats_;
  stats.frames = assembler_.stats().frames;
  stats.packet_gaps = assembler_.stats().packet_gaps;
  return stats;
}

}  // namespace wsdf::robosense
