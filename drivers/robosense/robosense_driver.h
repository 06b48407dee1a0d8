#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "core/common/sensor_time.h"
#include "drivers/robosense/lidar_frame.h"
#include "drivers/robosense/robosense_calibration.h"
#include "drivers/robosense/robosense_device_info.h"
#include "drivers/robosense/robosense_difop_decoder.h"
#include "drivers/robosense/robosense_frame_assembler.h"
#include "drivers/robosense/robosense_msop_decoder.h"

namespace wsdf::robosense {

/// Which clock stamps the points.
enum class TimeSource {
  /// Receive time of the packet (host clock, or the pcap record time on replay) minus the packet's
  /// duration, i.e. an estimate of its first firing (rs_driver's default). Works with unsynchronised
  /// LiDARs (the Helios capture's own clock says 2017).
  kHost,
  /// The packet's own timestamp (RS-16 YMD as UTC, Helios-16P UTC seconds+µs); packets whose
  /// timestamp is invalid are dropped. Use when the LiDAR is synchronised (PTP/GPS).
  kPacket,
};

/// Options of RoboSenseDriver (one LiDAR).
struct RoboSenseDriverOptions {
  /// Which LiDAR sends the packets (fixes the MSOP id, timestamp format, unit and timing).
  RoboSenseModel model = RoboSenseModel::kRs16;
  std::uint16_t msop_port = 6699;   ///< UDP destination port of MSOP (point) packets.
  std::uint16_t difop_port = 7788;  ///< UDP destination port of DIFOP (device info) packets.
  /// Return mode assumed until the first DIFOP says otherwise.
  ReturnMode initial_return_mode = ReturnMode::kStrongest;
  /// In dual-return mode, also emit the second return.
  bool keep_second_return = true;
  /// Frames start where the block azimuth crosses this angle, degrees [0, 360).
  double split_azimuth_deg = 0.0;
  /// Range filter, metres; 0 = the model's valid range (RS-16 0.4–230 m, Helios-16P 0.1–180 m).
  double min_range_m = 0.0;
  double max_range_m = 0.0;
  /// Metres per distance LSB; 0 = by model and firmware (RS-16: from the DIFOP, 0.005 until then).
  double distance_unit_m = 0.0;
  /// Clock that stamps frames and points (see TimeSource).
  TimeSource time_source = TimeSource::kHost;
  /// Optional angle file (one line per laser: `vertical_deg[,horizontal_deg]`); when set, DIFOP
  /// angles are ignored. Read by the caller with LoadAngleFile(); empty = none.
  std::string calibration_file;
  /// Azimuth jump between packets counted as a packet gap, degrees.
  double max_packet_azimuth_gap_deg = 1.0;

  std::string Validate() const;
};

/// Counters of RoboSenseDriver. Every rejected packet is counted exactly once.
struct RoboSenseDriverStats {
  std::uint64_t msop_packets = 0;   ///< MSOP packets decoded into points.
  std::uint64_t difop_packets = 0;  ///< DIFOP packets accepted.
  std::uint64_t msop_wrong_length = 0;
  std::uint64_t msop_wrong_header = 0;
  std::uint64_t msop_bad_block_flag = 0;
  std::uint64_t msop_bad_azimuth = 0;
  std::uint64_t msop_bad_timestamp = 0;         ///< Dropped under TimeSource::kPacket.
  std::uint64_t difop_rejected = 0;             ///< Wrong length, header or return mode.
  std::uint64_t difop_without_calibration = 0;  ///< Accepted, but angles unflashed or invalid.
  std::uint64_t calibration_updates = 0;        ///< Times the DIFOP angles replaced the previous ones.
  std::uint64_t unknown_port = 0;               ///< Datagrams to neither port.
  std::uint64_t points = 0;                     ///< Points emitted in frames.
  std::uint64_t dropped_out_of_range = 0;
  std::uint64_t frames = 0;
  std::uint64_t packet_gaps = 0;
};

/// One RoboSense LiDAR: routes datagrams by port to the MSOP and DIFOP decoders, keeps the
/// calibration (file > last valid DIFOP > model defaults), the return mode, the RPM and the distance
/// unit up to date, and assembles frames. The same entry point serves live UDP and pcap replay.
/// Not thread-safe: call from one thread (the frame callback runs inside OnPacket()/Flush()).
class RoboSenseDriver {
 public:
  using FrameCallback = RoboSenseFrameAssembler::FrameCallback;
  /// The two clocks of one MSOP packet's first firing: the host's estimate (receive time minus the
  /// packet's duration) and the LiDAR's own timestamp. Only packets with a valid timestamp.
  using PacketClockCallback = std::function<void(SensorTime host_stamp, SensorTime packet_stamp)>;

  /// Preconditions: options.Validate() empty; `file_calibration`, if any, valid.
  RoboSenseDriver(const RoboSenseDriverOptions& options, FrameCallback on_frame,
                  std::optional<RoboSenseCalibration> file_calibration = std::nullopt);

  /// One UDP payload sent to `dst_port`, received at `recv_time`.
  void OnPacket(std::uint16_t dst_port, std::span<const std::uint8_t> payload, SensorTime recv_time);
  /// Called from OnPacket() with the clock pair of every decoded MSOP packet (e.g. to fit a ClockMapper
  /// from the host clock to the LiDAR's), whichever time_source stamps the frames.
  void SetPacketClockCallback(PacketClockCallback callback) { on_packet_clock_ = std::move(callback); }
  /// Emits the frame in progress (end of a capture).
  void Flush();

  RoboSenseDriverStats stats() const;
  const std::optional<RoboSenseDeviceInfo>& device_info() const { return device_info_; }
  const RoboSenseCalibration& calibration() const { return msop_decoder_.calibration(); }
  /// Temperature of the last MSOP packet, °C.
  float temperature_c() const { return last_packet_.temperature_c; }

 private:
  void OnMsop(std::span<const std::uint8_t> payload, SensorTime recv_time);
  void OnDifop(std::span<const std::uint8_t> payload);
  void CountMsopError(MsopError error);
  void ApplyDeviceInfo(const RoboSenseDeviceInfo& info);

  RoboSenseDriverOptions options_;
  bool calibration_from_file_ = false;
  RoboSenseMsopDecoder msop_decoder_;
  RoboSenseDifopDecoder difop_decoder_;
  RoboSenseFrameAssembler assembler_;
  DecodedMsopPacket last_packet_;
  std::optional<RoboSenseDeviceInfo> device_info_;
  RoboSenseDriverStats stats_;
  PacketClockCallback on_packet_clock_;
};

}  // namespace wsdf::robosense
