#include "tools/synth/rs16_recording_synthesiser.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/common/pose2d.h"

namespace wsdf::synth {
namespace {

using robosense::kBlocksPerPacket;
using robosense::kCentidegreesPerTurn;
using robosense::kLaserCount;
using robosense::kRecordsPerBlock;

constexpr std::uint16_t kMsopPort = 6699;
constexpr std::uint16_t kDifopPort = 7788;
constexpr std::int32_t kMaxBlockAzimuthStepCdeg = 100;  // As the decoder: larger steps are gaps.

std::uint8_t Intensity(Surface surface) {
  switch (surface) {
    case Surface::kWall:
      return 100;
    case Surface::kFloor:
      return 30;
    case Surface::kCeiling:
      return 15;
    case Surface::kNone:
      return 0;
  }
  return 0;
}

}  // namespace

std::string Rs16SynthOptions::Validate() const {
  if (rpm != 300 && rpm != 600 && rpm != 1200) return "rpm must be 300, 600 or 1200";
  if (std::string error = world.Validate(); !error.empty()) return error;
  if (!(beam_boundary_guard_deg >= 0.0 && beam_boundary_guard_deg < 0.1)) {
    return "beam boundary guard must be in [0, 0.1) degrees";
  }
  if (!(difop_interval_s > 0.0 && difop_interval_s <= 10.0)) return "DIFOP interval must be in (0, 10] s";
  if (!(std::isfinite(temperature_c) && std::abs(temperature_c) < 200.0f)) return "temperature out of range";
  return {};
}

Rs16RecordingSynthesiser::Rs16RecordingSynthesiser(const Rs16SynthOptions& options)
    : options_(options),
      constants_(robosense::ModelConstants(robosense::RoboSenseModel::kRs16)),
      calibration_(robosense::RoboSenseCalibration::Defaults(robosense::RoboSenseModel::kRs16)),
      encoder_(robosense::RoboSenseModel::kRs16),
      world_([&] {
        RingReturnModelOptions world = options.world;
        world.lens_offset_m = robosense::ModelConstants(robosense::RoboSenseModel::kRs16).lens_rx_m;
        return world;
      }()) {
  assert(options_.Validate().empty());
  // The two lasers nearest to 0° carry the 2D scan.
  std::array<std::size_t, kLaserCount> order{};
  for (std::size_t i = 0; i < kLaserCount; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(calibration_.vertical_deg[a]) < std::abs(calibration_.vertical_deg[b]);
  });
  scan_laser_[order[0]] = scan_laser_[order[1]] = true;
  // The decoder's own single-precision fractions, so that both sides land on the same 0.01°.
  for (std::size_t j = 0; j < kRecordsPerBlock; ++j) {
    azimuth_fraction_[j] = static_cast<float>(constants_.firing_us[j]) /
                           static_cast<float>(constants_.single_block_azimuth_span_us);
  }
}

std::int64_t Rs16RecordingSynthesiser::TotalAzimuthCdeg(std::int64_t block) const {
  const double t_s = static_cast<double>(block) * constants_.single_block_duration_us * 1e-6;
  return std::llround(t_s * options_.rpm / 60.0 * kCentidegreesPerTurn);
}

const LaserScan& Rs16RecordingSynthesiser::ScanForRotation(const std::vector<LaserScan>& scans, SensorTime t0,
                                                           std::int64_t rotation) const {
  const SensorTime end = t0 + SensorDuration((rotation + 1) * 60'000'000'000 / options_.rpm);
  const auto it = std::lower_bound(scans.begin(), scans.end(), end,
                                   [](const LaserScan& s, SensorTime t) { return s.stamp < t; });
  if (it == scans.begin()) return *it;
  if (it == scans.end()) return scans.back();
  return (end - std::prev(it)->stamp) <= (it->stamp - end) ? *std::prev(it) : *it;
}

std::optional<double> Rs16RecordingSynthesiser::WallRange(const LaserScan& scan, double angle_rad) const {
  const double u = (angle_rad - scan.angle_min_rad) / scan.angle_increment_rad;
  const auto i = std::llround(u);
  const double increment_deg = std::abs(scan.angle_increment_rad) * 180.0 / std::numbers::pi;
  if (std::abs(u - static_cast<double>(i)) > 0.5 - options_.beam_boundary_guard_deg / increment_deg) {
    return std::nullopt;
  }
  const float range_m = scan.ranges_m[static_cast<std::size_t>(i)];
  if (!(std::isfinite(range_m) && range_m > 0.0f && double{range_m} < scan.range_max_m)) return std::nullopt;
  return double{range_m};
}

void Rs16RecordingSynthesiser::FillBlock(const LaserScan& scan, std::int32_t azimuth_cdeg,
                                         std::int32_t step_cdeg, robosense::MsopBlockContents* block) {
  block->azimuth_cdeg = static_cast<std::uint16_t>(azimuth_cdeg);
  const double beams = static_cast<double>(scan.ranges_m.size());
  for (std::size_t j = 0; j < kRecordsPerBlock; ++j) {
    const std::size_t laser = j % kLaserCount;
    const std::int32_t raw = azimuth_cdeg +
                             static_cast<std::int32_t>(static_cast<float>(step_cdeg) * azimuth_fraction_[j]) +
                             calibration_.horizontal_cdeg[laser];
    // The azimuth grows clockwise: the point's angle in the (REP 103) sensor frame is its negative.
    const double angle_rad = NormalizeAngle(-static_cast<double>(raw) * std::numbers::pi / 18000.0);
    const double u = (angle_rad - scan.angle_min_rad) / scan.angle_increment_rad;
    RingReturn hit;
    if (u > -0.5 && u < beams - 0.5) {
      hit = world_.Return(calibration_.vertical_deg[laser], scan_laser_[laser], WallRange(scan, angle_rad));
    }
    block->distance_raw[j] =
        robosense::RoboSensePacketEncoder::DistanceToRaw(hit.distance_m, constants_.distance_unit_m);
    if (block->distance_raw[j] == 0) hit.surface = Surface::kNone;
    block->intensity[j] = Intensity(hit.surface);
    stats_.wall_returns += hit.surface == Surface::kWall ? 1 : 0;
    stats_.floor_returns += hit.surface == Surface::kFloor ? 1 : 0;
    stats_.ceiling_returns += hit.surface == Surface::kCeiling ? 1 : 0;
    stats_.no_returns += hit.surface == Surface::kNone ? 1 : 0;
  }
}

robosense::MsopPacketContents Rs16RecordingSynthesiser::Packet(const std::vector<LaserScan>& scans,
                                                               SensorTime t0, std::int64_t first_block) {
  robosense::MsopPacketContents packet;
  packet.temperature_c = options_.temperature_c;
  const auto nominal_step = static_cast<std::int32_t>(
      std::lround(kCentidegreesPerTurn * options_.rpm / 60.0 * constants_.single_block_duration_us * 1e-6));
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    const std::int64_t total = TotalAzimuthCdeg(first_block + static_cast<std::int64_t>(k));
    const std::int64_t rotation = total / kCentidegreesPerTurn;
    const auto azimuth = static_cast<std::int32_t>(total % kCentidegreesPerTurn);
    std::int32_t step = nominal_step;
    if (k + 1 < kBlocksPerPacket) {
      const auto next = static_cast<std::int32_t>(
          TotalAzimuthCdeg(first_block + static_cast<std::int64_t>(k) + 1) % kCentidegreesPerTurn);
      std::int32_t diff = next - azimuth;
      if (diff < 0) diff += kCentidegreesPerTurn;
      if (diff <= kMaxBlockAzimuthStepCdeg) step = diff;
    }
    if (rotation != last_rotation_) {
      ++stats_.rotations;
      last_rotation_ = rotation;
    }
    FillBlock(ScanForRotation(scans, t0, rotation), azimuth, step, &packet.blocks[k]);
  }
  return packet;
}

bool Rs16RecordingSynthesiser::Write(const std::vector<LaserScan>& scans, PcapWriter* writer,
                                     std::string* error) {
  if (scans.empty()) {
    *error = "no scans to synthesise from";
    return false;
  }
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const double increment = scans[i].angle_increment_rad;
    if (scans[i].ranges_m.empty() || !std::isfinite(increment) || increment == 0.0 ||
        !std::isfinite(scans[i].angle_min_rad)) {
      *error = "scan " + std::to_string(i) + " has no beams or no valid angles";
      return false;
    }
    if (i > 0 && scans[i].stamp < scans[i - 1].stamp) {
      *error = "scans are not in time order (scan " + std::to_string(i) + ")";
      return false;
    }
  }
  const SensorTime t0 = scans.front().stamp;
  const auto block_ns = std::llround(constants_.single_block_duration_us * 1e3);
  const SensorDuration packet_duration(block_ns * static_cast<std::int64_t>(kBlocksPerPacket));
  robosense::DifopContents difop;
  difop.motor_rpm = static_cast<std::uint16_t>(options_.rpm);
  difop.calibration = calibration_;
  const auto difop_packet = encoder_.EncodeDifop(difop);
  SensorTime next_difop = t0;
  for (std::int64_t first_block = 0;; first_block += static_cast<std::int64_t>(kBlocksPerPacket)) {
    const SensorTime t_first = t0 + SensorDuration(first_block * block_ns);
    if (t_first > scans.back().stamp) break;
    if (t_first >= next_difop) {
      if (!writer->Write(t_first, kDifopPort, difop_packet)) {
        *error = "cannot write a DIFOP packet";
        return false;
      }
      ++stats_.difop_packets;
      next_difop += SensorDuration(std::llround(options_.difop_interval_s * 1e9));
    }
    robosense::MsopPacketContents contents = Packet(scans, t0, first_block);
    contents.stamp = t_first;
    if (!writer->Write(t_first + packet_duration, kMsopPort, encoder_.EncodeMsop(contents))) {
      *error = "cannot write an MSOP packet";
      return false;
    }
    ++stats_.msop_packets;
  }
  if (!writer->Flush()) {
    *error = "cannot flush the capture";
    return false;
  }
  return true;
}

}  // namespace wsdf::synth
