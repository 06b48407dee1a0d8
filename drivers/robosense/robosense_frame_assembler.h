#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/common/sensor_time.h"
#include "drivers/robosense/lidar_frame.h"
#include "drivers/robosense/robosense_msop_decoder.h"

namespace wsdf::robosense {

/// Options of RoboSenseFrameAssembler.
struct FrameAssemblerOptions {
  /// A frame starts at the first block whose azimuth reaches or crosses this angle, degrees [0, 360).
  double split_azimuth_deg = 0.0;
  /// A jump of the block azimuth between consecutive packets larger than this is a packet gap
  /// (lost packets), degrees. Consecutive blocks are ~0.2° apart at 600 rpm.
  double max_packet_azimuth_gap_deg = 1.0;
  /// A frame that grows beyond this many points is emitted early and counted (no split ever seen).
  std::uint32_t max_points_per_frame = 200000;

  std::string Validate() const;
};

/// Counters of RoboSenseFrameAssembler.
struct FrameAssemblerStats {
  std::uint64_t packets = 0;          ///< Packets added.
  std::uint64_t frames = 0;           ///< Frames emitted (including flushed and overflowing ones).
  std::uint64_t packet_gaps = 0;      ///< Azimuth jumps between packets above the gap threshold.
  std::uint64_t overflow_frames = 0;  ///< Frames emitted early because they grew too large.
};

/// Groups decoded MSOP packets into rotations, split at an azimuth crossing with block granularity
/// (the rs_driver rule of PROTOCOLS.md §1.12: with `prev` unwrapped, a block at azimuth `a` starts a
/// new frame when prev < split <= a; the first `prev` is the split angle itself). The first frame of
/// a stream is partial; Flush() emits the unfinished one. See LidarFrame for the stamp convention.
/// Not thread-safe; the frame callback runs on the caller's thread, inside AddPacket()/Flush().
class RoboSenseFrameAssembler {
 public:
  using FrameCallback = std::function<void(LidarFrame&& frame)>;

  /// Precondition: options.Validate() is empty.
  RoboSenseFrameAssembler(const FrameAssemblerOptions& options, FrameCallback on_frame);

  /// Adds one decoded packet whose first firing happened at `packet_stamp`.
  void AddPacket(const DecodedMsopPacket& packet, SensorTime packet_stamp);
  /// Emits the frame in progress, if it has any packets.
  void Flush();
  /// Drops the frame in progress and restarts split detection (e.g. after a model change).
  void Reset();

  const FrameAssemblerStats& stats() const { return stats_; }

 private:
  bool IsNewFrame(std::int32_t azimuth_cdeg);
  void CheckGap(const DecodedMsopPacket& packet);
  void AppendBlock(const DecodedMsopPacket& packet, std::size_t block, SensorTime packet_stamp);
  void Emit();

  FrameAssemblerOptions options_;
  FrameCallback on_frame_;
  FrameAssemblerStats stats_;
  std::int32_t split_cdeg_ = 0;
  std::int32_t gap_cdeg_ = 0;
  std::int32_t previous_azimuth_cdeg_ = 0;     // Last block azimuth, unwrapped for the split test.
  std::int32_t last_block_azimuth_cdeg_ = -1;  // Raw azimuth of the previous packet's last block.
  LidarFrame frame_;
  bool frame_open_ = false;
  std::uint64_t next_sequence_ = 0;
};

}  // namespace wsdf::robosense
