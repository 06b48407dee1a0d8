#include "drivers/robosense/robosense_frame_assembler.h"

#include <cmath>
#include <utility>

namespace wsdf::robosense {

std::string FrameAssemblerOptions::Validate() const {
  if (!(split_azimuth_deg >= 0.0 && split_azimuth_deg < 360.0))
    return "split_azimuth_deg must be in [0, 360)";
  if (!(max_packet_azimuth_gap_deg > 0.0 && max_packet_azimuth_gap_deg < 360.0)) {
    return "max_packet_azimuth_gap_deg must be in (0, 360)";
  }
  if (max_points_per_frame < kPointsPerPacket) return "max_points_per_frame must hold at least one packet";
  return {};
}

RoboSenseFrameAssembler::RoboSenseFrameAssembler(const FrameAssemblerOptions& options, FrameCallback on_frame)
    : options_(options),
      on_frame_(std::move(on_frame)),
      split_cdeg_(static_cast<std::int32_t>(std::lround(options.split_azimuth_deg * 100.0))),
      gap_cdeg_(static_cast<std::int32_t>(std::lround(options.max_packet_azimuth_gap_deg * 100.0))),
      previous_azimuth_cdeg_(split_cdeg_) {}

void RoboSenseFrameAssembler::AddPacket(const DecodedMsopPacket& packet, SensorTime packet_stamp) {
  ++stats_.packets;
  CheckGap(packet);
  bool counted_in_frame = false;
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    if (IsNewFrame(packet.block_azimuth_cdeg[k]) && frame_open_) {
      Emit();
      frame_.starts_at_split = true;
      counted_in_frame = false;
    }
    if (!counted_in_frame) {
      counted_in_frame = true;
      ++frame_.packet_count;
    }
    AppendBlock(packet, k, packet_stamp);
  }
  frame_.temperature_c = packet.temperature_c;
  last_block_azimuth_cdeg_ = packet.block_azimuth_cdeg[kBlocksPerPacket - 1];
  if (frame_.points.size() > options_.max_points_per_frame) {
    ++stats_.overflow_frames;
    Emit();
  }
}

bool RoboSenseFrameAssembler::IsNewFrame(std::int32_t azimuth_cdeg) {
  if (azimuth_cdeg < previous_azimuth_cdeg_) previous_azimuth_cdeg_ -= kCentidegreesPerTurn;
  const bool crossed = previous_azimuth_cdeg_ < split_cdeg_ && split_cdeg_ <= azimuth_cdeg;
  previous_azimuth_cdeg_ = azimuth_cdeg;
  return crossed;
}

void RoboSenseFrameAssembler::CheckGap(const DecodedMsopPacket& packet) {
  if (last_block_azimuth_cdeg_ < 0) return;
  std::int32_t jump = packet.block_azimuth_cdeg[0] - last_block_azimuth_cdeg_;
  if (jump < 0) jump += kCentidegreesPerTurn;
  if (jump > gap_cdeg_) {
    ++stats_.packet_gaps;
    ++frame_.packet_gaps;
  }
}

void RoboSenseFrameAssembler::AppendBlock(const DecodedMsopPacket& packet, std::size_t block,
                                          SensorTime packet_stamp) {
  const SensorTime block_stamp =
      packet_stamp +
      std::chrono::duration_cast<SensorDuration>(std::chrono::duration<double>(packet.block_offset_s[block]));
  if (!frame_open_) {
    frame_open_ = true;
    frame_.stamp = block_stamp;
  }
  const double packet_offset_s = ToSeconds(packet_stamp - frame_.stamp);
  const auto begin = packet.points.begin() + packet.block_first_point[block];
  const auto end = packet.points.begin() + packet.block_first_point[block + 1];
  const std::size_t first = frame_.points.size();
  frame_.points.insert(frame_.points.end(), begin, end);
  for (std::size_t i = first; i < frame_.points.size(); ++i) {
    LidarPoint& point = frame_.points[i];
    point.time_offset_s = static_cast<float>(packet_offset_s + static_cast<double>(point.time_offset_s));
  }
}

void RoboSenseFrameAssembler::Flush() {
  if (frame_open_) Emit();
}

void RoboSenseFrameAssembler::Reset() {
  frame_ = LidarFrame{};
  frame_open_ = false;
  previous_azimuth_cdeg_ = split_cdeg_;
  last_block_azimuth_cdeg_ = -1;
}

void RoboSenseFrameAssembler::Emit() {
  LidarFrame done = std::move(frame_);
  done.sequence = next_sequence_++;
  frame_ = LidarFrame{};
  // The next turn has about as many points: allocate once instead of growing point by point.
  frame_.points.reserve(done.points.size() + done.points.size() / 8);
  frame_.starts_at_split = false;
  frame_open_ = false;
  ++stats_.frames;
  if (on_frame_) on_frame_(std::move(done));
}

}  // namespace wsdf::robosense
