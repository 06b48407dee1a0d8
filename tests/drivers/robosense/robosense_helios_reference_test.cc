// The real Helios-16P capture decodes to nebula's reference clouds point by point.
//
// Conventions of the reference (tests/data/robosense/README.md): frames are split at 0° with block
// granularity and the first (partial) rotation is the first file; points are in packet order; returns
// closer than 0.2 m are dropped; angles come from nebula's RobosenseHelios16P.csv as nebula reads it
// (8.90° becomes 8.89° by single-precision truncation), given here by helios16p-reference-angles.csv.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drivers/robosense/robosense_angle_file.h"
#include "drivers/robosense/robosense_driver.h"
#include "robosense_test_util.h"

namespace wsdf::robosense {
namespace {

const std::vector<std::string> kReferenceFiles = {"1691031766781547066.pcd", "1691031766880833506.pcd",
                                                  "1691031766980937333.pcd", "1691031767081713313.pcd"};

RoboSenseDriverOptions ReferenceOptions() {
  RoboSenseDriverOptions options;
  options.model = RoboSenseModel::kHelios16P;
  options.min_range_m = 0.2;
  options.max_range_m = 180.0;
  return options;
}

std::vector<LidarFrame> DecodeCapture(const RoboSenseDriverOptions& options,
                                      std::optional<RoboSenseCalibration> calibration,
                                      RoboSenseDriverStats* stats = nullptr) {
  std::vector<LidarFrame> frames;
  RoboSenseDriver driver(
      options, [&](LidarFrame&& frame) { frames.push_back(std::move(frame)); }, calibration);
  for (const auto& packet : test_util::ReadCapture(test_util::DataPath("helios16p.pcap"))) {
    driver.OnPacket(packet.port, packet.payload, packet.time);
  }
  if (stats != nullptr) *stats = driver.stats();
  return frames;
}

TEST(RoboSenseHeliosReferenceTest, CaptureMatchesNebulaPointByPoint) {
  const AngleFileResult angles = LoadAngleFile(test_util::DataPath("helios16p-reference-angles.csv"));
  ASSERT_TRUE(angles.calibration.has_value()) << angles.error;
  RoboSenseDriverStats stats;
  const std::vector<LidarFrame> frames = DecodeCapture(ReferenceOptions(), angles.calibration, &stats);
  EXPECT_EQ(stats.msop_packets, 750u);
  EXPECT_EQ(stats.difop_packets, 1u);
  EXPECT_EQ(stats.packet_gaps, 0u);
  ASSERT_GE(frames.size(), kReferenceFiles.size());
  for (std::size_t f = 0; f < kReferenceFiles.size(); ++f) {
    const auto reference =
        test_util::ReadReferencePcd(test_util::DataPath("helios16p-reference/" + kReferenceFiles[f]));
    ASSERT_FALSE(reference.empty()) << kReferenceFiles[f];
    ASSERT_EQ(frames[f].points.size(), reference.size()) << kReferenceFiles[f];
    double max_error_m = 0.0;
    for (std::size_t i = 0; i < reference.size(); ++i) {
      const LidarPoint& p = frames[f].points[i];
      const test_util::ReferencePoint& r = reference[i];
      max_error_m =
          std::max(max_error_m, std::hypot(static_cast<double>(p.x_m) - r.x, static_cast<double>(p.y_m) - r.y,
                                           static_cast<double>(p.z_m) - r.z));
      ASSERT_EQ(p.ring, r.channel) << kReferenceFiles[f] << " point " << i;
      ASSERT_EQ(static_cast<double>(p.intensity), r.intensity) << kReferenceFiles[f] << " point " << i;
    }
    EXPECT_LE(max_error_m, 1e-3) << kReferenceFiles[f];
  }
}

TEST(RoboSenseHeliosReferenceTest, FirstFrameIsThePartialRotationAndTheOthersStartAtTheSplit) {
  const std::vector<LidarFrame> frames = DecodeCapture(ReferenceOptions(), std::nullopt);
  ASSERT_EQ(frames.size(), 5u);  // Five crossings of 0 deg in the 0.5 s capture.
  EXPECT_FALSE(frames[0].starts_at_split);
  for (std::size_t f = 1; f < frames.size(); ++f) {
    EXPECT_TRUE(frames[f].starts_at_split);
    EXPECT_NEAR(ToSeconds(frames[f].stamp - frames[f - 1].stamp), f == 1 ? 0.0987 : 0.1, 0.002);
  }
}

TEST(RoboSenseHeliosReferenceTest, DifopAnglesGiveTheSamePointCounts) {
  // Without the file the DIFOP angles apply once it arrives (packet 544); the range filter and the
  // split do not depend on the angles, so the counts per rotation are the reference's.
  RoboSenseDriverStats stats;
  const std::vector<LidarFrame> frames = DecodeCapture(ReferenceOptions(), std::nullopt, &stats);
  EXPECT_EQ(stats.calibration_updates, 1u);
  ASSERT_GE(frames.size(), kReferenceFiles.size());
  for (std::size_t f = 0; f < kReferenceFiles.size(); ++f) {
    EXPECT_EQ(
        frames[f].points.size(),
        test_util::ReadReferencePcd(test_util::DataPath("helios16p-reference/" + kReferenceFiles[f])).size());
  }
}

TEST(RoboSenseHeliosReferenceTest, PacketClockGivesTheSensorsOwnTime) {
  RoboSenseDriverOptions options = ReferenceOptions();
  options.time_source = TimeSource::kPacket;
  const std::vector<LidarFrame> frames = DecodeCapture(options, std::nullopt);
  ASSERT_FALSE(frames.empty());
  // The unit's clock was not synchronised: its first packet says 1483724884.201573 s (2017-01-06).
  EXPECT_NEAR(ToSeconds(frames[0].stamp), 1483724884.201573, 1e-6);
}

}  // namespace
}  // namespace wsdf::robosense
