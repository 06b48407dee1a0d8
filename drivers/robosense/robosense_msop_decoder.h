#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/sensor_time.h"
#include "drivers/robosense/lidar_point.h"
#include "drivers/robosense/robosense_calibration.h"
#include "drivers/robosense/robosense_model.h"

namespace wsdf::robosense {

/// Why an MSOP packet was rejected.
enum class MsopError { kNone, kWrongLength, kWrongHeader, kBadBlockFlag, kBadAzimuth };

std::string_view MsopErrorName(MsopError error);

/// Settings of the MSOP decoder that DIFOP or configuration can change.
struct MsopDecoderSettings {
  /// Dual return: a block is one firing sequence with two returns (records 16..31 = 2nd return).
  bool dual_return = false;
  /// In dual return, also emit the second return (records 16..31).
  bool keep_second_return = true;
  /// Metres per distance LSB; 0 = the model's default.
  double distance_unit_m = 0.0;
  /// Returns closer than this or farther than max_range_m are dropped (raw 0 = no return), metres.
  double min_range_m = 0.0;
  double max_range_m = 0.0;
  /// Motor speed used for the nominal azimuth step of the last block, rev/min (DIFOP MOT_SPD).
  double motor_rpm = 600.0;

  /// Empty if usable.
  std::string Validate() const;
};

/// One decoded MSOP packet. Points are in packet order; their `time_offset_s` is relative to the
/// packet's first firing (block 0, record 0). Buffers are reused across Decode() calls.
struct DecodedMsopPacket {
  SensorTime sensor_stamp{};        ///< The packet's own timestamp (time of its first firing).
  bool sensor_stamp_valid = false;  ///< False when the timestamp bytes are not a valid time.
  float temperature_c = 0.0f;
  double duration_s = 0.0;  ///< Time from the first to the first firing of the next packet.
  std::array<std::uint16_t, kBlocksPerPacket> block_azimuth_cdeg{};     ///< Raw block azimuths, 0.01°.
  std::array<std::uint32_t, kBlocksPerPacket + 1> block_first_point{};  ///< Index into `points`.
  std::array<double, kBlocksPerPacket> block_offset_s{};  ///< First firing of each block after block 0.
  std::vector<LidarPoint> points;
  std::uint32_t dropped_out_of_range = 0;  ///< Records dropped by the range filter (incl. raw 0).
};

/// Decodes MSOP (point data) packets of one RoboSense model: bytes -> points in the sensor frame.
/// Pure computation; not thread-safe per instance (owns lookup tables only, no I/O).
///
/// Geometry (PROTOCOLS.md §1.4, §1.7): record j of block k is at azimuth
/// az_k + floor(Δ_k · firing_j / block_span) + horizontal_offset(laser), Δ_k = az_{k+1} − az_k (the
/// nominal step for the last block or across a gap > 1°); x = d·cosω·cosα + Rx·cosα₀,
/// y = −d·cosω·sinα − Rx·sinα₀, z = d·sinω + Rz. Timing: §1.3 (RS-16) and §1.15 (Helios-16P).
class RoboSenseMsopDecoder {
 public:
  explicit RoboSenseMsopDecoder(RoboSenseModel model);

  /// Uses `calibration` from now on (rings are recomputed). Precondition: calibration.Validate() empty.
  void SetCalibration(const RoboSenseCalibration& calibration);
  /// Precondition: settings.Validate() empty.
  void SetSettings(const MsopDecoderSettings& settings);

  const RoboSenseCalibration& calibration() const { return calibration_; }
  const MsopDecoderSettings& settings() const { return settings_; }
  RoboSenseModel model() const { return constants_.model; }

  /// Decodes `bytes` into `*out`. On error `*out` holds no points.
  MsopError Decode(std::span<const std::uint8_t> bytes, DecodedMsopPacket* out) const;

 private:
  MsopError CheckPacket(std::span<const std::uint8_t> bytes) const;
  void DecodeHeader(std::span<const std::uint8_t> bytes, DecodedMsopPacket* out) const;
  void DecodeBlock(std::span<const std::uint8_t> bytes, std::size_t block, std::int32_t azimuth_step,
                   double block_offset_s, DecodedMsopPacket* out) const;
  void UpdateDerived();

  const RoboSenseModelConstants& constants_;
  RoboSenseCalibration calibration_;
  MsopDecoderSettings settings_;
  // Derived from the above.
  std::array<std::uint16_t, kLaserCount> rings_{};
  std::array<float, kLaserCount> cos_vertical_{};
  std::array<float, kLaserCount> sin_vertical_{};
  std::array<float, kRecordsPerBlock> azimuth_fraction_{};
  std::array<double, kRecordsPerBlock> record_offset_s_{};
  double distance_unit_m_ = 0.0;
  double block_step_s_ = 0.0;
  std::int32_t nominal_azimuth_step_cdeg_ = 0;
};

}  // namespace wsdf::robosense
