#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/sensor_time.h"
#include "drivers/robosense/pcap_writer.h"
#include "drivers/robosense/robosense_calibration.h"
#include "drivers/robosense/robosense_model.h"
#include "drivers/robosense/robosense_packet_encoder.h"
#include "tools/synth/ring_return_model.h"

namespace wsdf::synth {

/// Options of Rs16RecordingSynthesiser.
struct Rs16SynthOptions {
  /// Motor speed, rev/min: 300, 600 or 1200 (the RS-16's settings; 600 = 10 Hz).
  int rpm = 600;
  /// The world around the sensor (mount and ceiling heights; the lens offset is the model's).
  RingReturnModelOptions world;
  /// Firings closer than this to the midpoint between two 2D beams get no 2D range (no wall), degrees:
  /// keeps the nearest-beam choice unambiguous for a decoder that quantises azimuths to 0.01°.
  double beam_boundary_guard_deg = 0.02;
  /// Time between DIFOP packets, seconds.
  double difop_interval_s = 1.0;
  /// Temperature written into every MSOP packet, °C.
  float temperature_c = 40.0f;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Counters of one Rs16RecordingSynthesiser::Write().
struct Rs16SynthStats {
  std::uint64_t msop_packets = 0;
  std::uint64_t difop_packets = 0;
  std::uint64_t rotations = 0;        ///< Rotations started.
  std::uint64_t wall_returns = 0;     ///< Records hitting a wall of the 2D scan.
  std::uint64_t floor_returns = 0;    ///< Records hitting the floor.
  std::uint64_t ceiling_returns = 0;  ///< Records hitting the ceiling.
  std::uint64_t no_returns = 0;       ///< Records with distance 0.
};

/// Synthesises an RS-16 capture (single return, nominal calibration) from a sequence of 2D scans taken at
/// the sensor's position (laser frame = sensor frame, mounted level). The motor turns at a constant `rpm`
/// from azimuth 0 at the first scan's stamp; MSOP packets follow the RS-16 timing (12 blocks of 2 × 55.5 µs,
/// one packet every 1.332 ms), each rotation (azimuth 0 → 360°) shows the 2D scan nearest in time to the
/// rotation's END (the time a driver's frame would be stamped "fresh"), unchanged for the whole rotation
/// (no motion is synthesised within it). The two lasers nearest to 0° elevation (±1°: rings 7 and 8) carry
/// the 2D ranges (nearest 2D beam to each firing's azimuth); the others see floor, ceiling or the same
/// walls (RingReturnModel). Azimuths outside the 2D field of view get no return on any laser.
/// Each MSOP packet is stamped (RS-16 YMD) with its first firing and captured at its last (first + 1.332
/// ms, as a receiver sees it); a DIFOP (rpm, calibration, 0.5 cm firmware) goes out every
/// difop_interval_s. Not thread-safe.
class Rs16RecordingSynthesiser {
 public:
  /// `options` must be valid (asserted).
  explicit Rs16RecordingSynthesiser(const Rs16SynthOptions& options);

  /// Writes packets from the first scan's stamp to the last's. False with `*error` on a write failure or
  /// when `scans` is empty or not time-ordered.
  bool Write(const std::vector<LaserScan>& scans, PcapWriter* writer, std::string* error);

  const Rs16SynthStats& stats() const { return stats_; }

 private:
  robosense::MsopPacketContents Packet(const std::vector<LaserScan>& scans, SensorTime t0,
                                       std::int64_t first_block);
  void FillBlock(const LaserScan& scan, std::int32_t azimuth_cdeg, std::int32_t step_cdeg,
                 robosense::MsopBlockContents* block);
  std::optional<double> WallRange(const LaserScan& scan, double angle_rad) const;
  std::int64_t TotalAzimuthCdeg(std::int64_t block) const;
  const LaserScan& ScanForRotation(const std::vector<LaserScan>& scans, SensorTime t0,
                                   std::int64_t rotation) const;

  Rs16SynthOptions options_;
  const robosense::RoboSenseModelConstants& constants_;
  robosense::RoboSenseCalibration calibration_;
  robosense::RoboSensePacketEncoder encoder_;
  RingReturnModel world_;
  std::array<bool, robosense::kLaserCount> scan_laser_{};
  std::array<float, robosense::kRecordsPerBlock> azimuth_fraction_{};
  std::int64_t last_rotation_ = -1;
  Rs16SynthStats stats_;
};

}  // namespace wsdf::synth
