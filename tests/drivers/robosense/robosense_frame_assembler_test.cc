#include "drivers/robosense/robosense_frame_assembler.h"

#include <gtest/gtest.h>

#include <vector>

namespace wsdf::robosense {
namespace {

constexpr double kBlockStepS = 55.5e-6;

// A decoded packet whose blocks start at `first_azimuth_cdeg` and advance by `step_cdeg`, with one
// point per block (ring = block index) fired at the block start.
DecodedMsopPacket MakePacket(int first_azimuth_cdeg, int step_cdeg = 20) {
  DecodedMsopPacket packet;
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    packet.block_azimuth_cdeg[k] =
        static_cast<std::uint16_t>((first_azimuth_cdeg + step_cdeg * static_cast<int>(k)) % 36000);
    packet.block_offset_s[k] = kBlockStepS * static_cast<double>(k);
    packet.block_first_point[k] = static_cast<std::uint32_t>(k);
    LidarPoint point;
    point.ring = static_cast<std::uint16_t>(k);
    point.time_offset_s = static_cast<float>(packet.block_offset_s[k]);
    packet.points.push_back(point);
  }
  packet.block_first_point[kBlocksPerPacket] = kBlocksPerPacket;
  packet.duration_s = kBlockStepS * kBlocksPerPacket;
  return packet;
}

SensorTime AtSeconds(double seconds) { return SensorTimeFromSeconds(seconds); }

class RoboSenseFrameAssemblerTest : public ::testing::Test {
 protected:
  void Make(const FrameAssemblerOptions& options = {}) {
    assembler_ =
        std::make_unique<RoboSenseFrameAssembler>(options, [this](LidarFrame&& f) { frames_.push_back(f); });
  }
  // Feeds packets from `first_azimuth` on, `count` of them, 12 blocks x 0.2 deg each.
  void Feed(int first_azimuth_cdeg, int count, double start_s = 100.0) {
    for (int i = 0; i < count; ++i) {
      assembler_->AddPacket(MakePacket(first_azimuth_cdeg + 240 * i),
                            AtSeconds(start_s + i * kBlockStepS * kBlocksPerPacket));
    }
  }
  std::unique_ptr<RoboSenseFrameAssembler> assembler_;
  std::vector<LidarFrame> frames_;
};

TEST_F(RoboSenseFrameAssemblerTest, SplitsAtTheWrapWithBlockGranularity) {
  Make();
  Feed(35000, 6);  // 350.00 .. 364.00 deg: the wrap falls inside packet 4 (blocks at 359.80, 0.00).
  ASSERT_EQ(frames_.size(), 1u);
  const LidarFrame& first = frames_[0];
  EXPECT_FALSE(first.starts_at_split);
  EXPECT_EQ(first.points.size(), 4u * 12u + 2u);  // 350.00..359.80 = 50 blocks.
  EXPECT_EQ(first.packet_count, 5u);
  assembler_->Flush();
  ASSERT_EQ(frames_.size(), 2u);
  const LidarFrame& second = frames_[1];
  EXPECT_TRUE(second.starts_at_split);
  EXPECT_EQ(second.points.size(), 6u * 12u - 50u);
  EXPECT_EQ(second.points.front().ring, 2u);  // Block 2 of packet 4 is the first at 0.00 deg.
  EXPECT_EQ(second.sequence, 1u);
}

TEST_F(RoboSenseFrameAssemblerTest, FrameStampIsTheFirstBlockAndOffsetsAreRelativeToIt) {
  Make();
  Feed(35000, 6);
  assembler_->Flush();
  ASSERT_EQ(frames_.size(), 2u);
  EXPECT_EQ(frames_[0].stamp, AtSeconds(100.0));
  const double second_start_s = 100.0 + 4 * 12 * kBlockStepS + 2 * kBlockStepS;
  EXPECT_NEAR(ToSeconds(frames_[1].stamp), second_start_s, 1e-9);
  EXPECT_NEAR(frames_[1].points.front().time_offset_s, 0.0, 1e-7);
  EXPECT_NEAR(frames_[1].points.back().time_offset_s, (6 * 12 - 50 - 1) * kBlockStepS, 1e-7);
}

TEST_F(RoboSenseFrameAssemblerTest, SplitsAtConfiguredAzimuth) {
  FrameAssemblerOptions options;
  options.split_azimuth_deg = 180.0;
  Make(options);
  Feed(17000, 10);  // 170 .. 194 deg.
  ASSERT_EQ(frames_.size(), 1u);
  EXPECT_EQ(frames_[0].points.size(), 50u);  // 170.00 .. 179.80 deg.
  Feed(35000, 10);                           // Crossing 0 deg does not split.
  EXPECT_EQ(frames_.size(), 1u);
}

TEST_F(RoboSenseFrameAssemblerTest, OneFramePerTurn) {
  Make();
  Feed(0, 150 * 3 + 1);  // Three turns at 2.4 deg per packet.
  EXPECT_EQ(frames_.size(), 3u);
  EXPECT_EQ(frames_[1].points.size(), 150u * 12u);
  EXPECT_EQ(assembler_->stats().packet_gaps, 0u);
}

TEST_F(RoboSenseFrameAssemblerTest, CountsAzimuthGapsBetweenPackets) {
  Make();
  Feed(1000, 3);
  assembler_->AddPacket(MakePacket(1000 + 240 * 6), AtSeconds(101.0));  // Three packets lost.
  assembler_->Flush();
  EXPECT_EQ(assembler_->stats().packet_gaps, 1u);
  ASSERT_EQ(frames_.size(), 1u);
  EXPECT_EQ(frames_[0].packet_gaps, 1u);
}

TEST_F(RoboSenseFrameAssemblerTest, OverlongFrameIsEmittedEarly) {
  FrameAssemblerOptions options;
  options.max_points_per_frame = 384;
  Make(options);
  for (int i = 0; i < 40; ++i)
    assembler_->AddPacket(MakePacket(1000, 0), AtSeconds(100.0 + i));  // Never crosses.
  EXPECT_GT(assembler_->stats().overflow_frames, 0u);
  EXPECT_EQ(frames_.size(), assembler_->stats().overflow_frames);
}

TEST_F(RoboSenseFrameAssemblerTest, OptionsValidate) {
  FrameAssemblerOptions options;
  EXPECT_EQ(options.Validate(), "");
  options.split_azimuth_deg = 360.0;
  EXPECT_NE(options.Validate(), "");
  options.split_azimuth_deg = 0.0;
  options.max_packet_azimuth_gap_deg = 0.0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf::robosense
