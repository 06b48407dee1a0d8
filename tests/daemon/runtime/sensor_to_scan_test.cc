// The sensor-to-scan stage on real data: the Helios-16P capture (LiDAR only) and an RS-16 + CAN recording
// synthesised from the real CSAIL log, fed in time order as the daemon's pipeline feeds it.
#include "daemon/runtime/sensor_to_scan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "daemon/config/can_config_loader.h"
#include "drivers/can/candump_log_reader.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "drivers/robosense/pcap_packet_source.h"
#include "drivers/robosense/robosense_driver.h"
#include "tools/synth/recording_synthesis.h"

namespace wsdf::runtime {
namespace {

const std::filesystem::path kData = WSDF_TEST_DATA_DIR;
const std::filesystem::path kCanMap = std::filesystem::path(WSDF_SOURCE_DIR) / "config/can/example.yaml";

std::vector<LidarFrame> ReadFrames(const std::filesystem::path& pcap, robosense::RoboSenseModel model) {
  std::vector<LidarFrame> frames;
  robosense::RoboSenseDriverOptions options;
  options.model = model;
  robosense::RoboSenseDriver driver(options, [&](LidarFrame&& frame) { frames.push_back(std::move(frame)); });
  PcapSourceOptions source_options;
  source_options.rate = 0.0;
  std::string error;
  auto source = PcapPacketSource::Open(pcap.string(), source_options, &error);
  EXPECT_NE(source, nullptr) << error;
  if (!source) return frames;
  EXPECT_EQ(source->Run([&](SensorTime t, std::uint16_t port, std::span<const std::uint8_t> payload) {
    driver.OnPacket(port, payload, t);
  }),
            "");
  driver.Flush();
  return frames;
}

SensorToScanOptions RingSelection() {
  SensorToScanOptions options;
  options.projection.mode = ProjectionMode::kRingSelection;
  options.projection.rings = {7, 8};
  options.projection.beams = 720;
  options.projection.max_range_m = 81.0;
  return options;
}

TEST(SensorToScanTest, HeliosCaptureGivesLidarOnlyScansOfTheStaticScene) {
  const std::vector<LidarFrame> frames =
      ReadFrames(kData / "robosense/helios16p.pcap", robosense::RoboSenseModel::kHelios16P);
  ASSERT_GE(frames.size(), 5u);
  SensorToScan stage(RingSelection(), nullptr);  // Helios-16P rings 7 and 8 are its -1° and +1° lasers.
  EXPECT_FALSE(stage.has_odometry_input());
  ProjectedScan scan;
  std::vector<LaserScan> scans;
  for (const LidarFrame& frame : frames) {
    if (!stage.AddLidarFrame(frame, &scan)) continue;
    EXPECT_FALSE(scan.T_odom_base);
    EXPECT_EQ(scan.projection.deskewed, 0u);
    EXPECT_GT(scan.scan.stamp, frame.stamp);  // Stamped at the frame's last point.
    EXPECT_LT(ToSeconds(scan.scan.stamp - frame.stamp), 0.11);
    scans.push_back(scan.scan);
  }
  EXPECT_EQ(stage.stats().frames, frames.size());
  EXPECT_EQ(stage.stats().scans + stage.stats().sparse_frames, frames.size());
  EXPECT_EQ(stage.stats().scans_without_odometry, stage.stats().scans);
  ASSERT_GE(scans.size(), 4u);
  // A static scene: two full rotations see the same ranges in most bins (within a few centimetres).
  const LaserScan& a = scans[scans.size() - 2];
  const LaserScan& b = scans.back();
  std::size_t both = 0, same = 0;
  for (std::size_t i = 0; i < a.ranges_m.size(); ++i) {
    if (double{a.ranges_m[i]} >= a.range_max_m || double{b.ranges_m[i]} >= b.range_max_m) continue;
    ++both;
    same += std::abs(a.ranges_m[i] - b.ranges_m[i]) < 0.05f ? 1u : 0u;
  }
  std::printf("bins with a return in both rotations: %zu, same within 5 cm: %zu\n", both, same);
  EXPECT_GT(both, 200u);  // Measured: 230 of 720 bins (much of the scene is beyond the ±1° lasers).
  // Measured: 216 of 230.
  EXPECT_GT(static_cast<double>(same), 0.9 * static_cast<double>(both));
}

class SensorToScanSynthTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wsdf_s2s_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    std::filesystem::create_directories(dir_);
    request_.carmen_log = kData / "carmen/mit-csail.clf";
    request_.pcap = dir_ / "synth.pcap";
    request_.candump = dir_ / "synth.log";
    request_.can_map = kCanMap;
    request_.first_scan = 55;  // The robot turns and drives over scans 55..74.
    request_.max_scans = 20;
    synth::SynthesisReport report;
    std::string error;
    ASSERT_TRUE(synth::SynthesiseRecording(request_, &report, &error)) << error;
    std::vector<std::string> errors;
    can_ = LoadCanConfig(kCanMap, &errors);
    ASSERT_TRUE(can_) << errors.front();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::vector<can::CanFrame> ReadCan() {
    std::vector<can::CanFrame> frames;
    std::string error;
    auto reader = can::CandumpLogReader::Open(request_.candump, &error);
    EXPECT_NE(reader, nullptr) << error;
    while (reader && true) {
      const auto record = reader->Next();
      if (!record) break;
      frames.push_back(record->frame);
    }
    return frames;
  }

  std::filesystem::path dir_;
  synth::SynthesisRequest request_;
  std::optional<CanConfig> can_;
};

TEST_F(SensorToScanSynthTest, CanOdometryDeskewsTheScansAndGivesTheirOdometryPose) {
  const std::vector<LidarFrame> frames = ReadFrames(request_.pcap, robosense::RoboSenseModel::kRs16);
  const std::vector<can::CanFrame> can_frames = ReadCan();
  ASSERT_GE(frames.size(), 30u);
  ASSERT_GT(can_frames.size(), 100u);
  SensorToScan stage(RingSelection(), &*can_);
  ASSERT_TRUE(stage.has_odometry_input());
  SensorToScan lidar_only(RingSelection(), nullptr);
  // As in the daemon: a frame is complete when the next rotation begins, by which time the CAN frames of
  // its last milliseconds have arrived.
  std::size_t next_can = 0;
  std::vector<Pose2D> T_odom_base;
  std::vector<double> deskew_shifts_m;
  ProjectedScan scan, raw;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const SensorTime complete_at = f + 1 < frames.size() ? frames[f + 1].stamp : SensorTime::max();
    while (next_can < can_frames.size() && can_frames[next_can].stamp <= complete_at)
      stage.AddCanFrame(can_frames[next_can++]);
    const bool made = stage.AddLidarFrame(frames[f], &scan);
    ASSERT_EQ(made, lidar_only.AddLidarFrame(frames[f], &raw)) << "frame " << f;
    if (!made) continue;
    ASSERT_TRUE(scan.T_odom_base) << "frame " << f;
    if (f > 0) {  // The first frame starts before the first wheel sample.
      EXPECT_EQ(scan.projection.deskewed, scan.projection.binned + scan.projection.dropped_by_range)
          << "frame " << f;
    }
    T_odom_base.push_back(*scan.T_odom_base);
    for (std::size_t i = 0; i < scan.scan.ranges_m.size(); ++i) {
      if (double{scan.scan.ranges_m[i]} < 10.0 && double{raw.scan.ranges_m[i]} < 10.0)
        deskew_shifts_m.push_back(double{std::abs(scan.scan.ranges_m[i] - raw.scan.ranges_m[i])});
    }
  }
  EXPECT_EQ(stage.stats().scans_without_odometry, 0u);
  EXPECT_EQ(stage.stats().deskewed_scans, stage.stats().scans);
  EXPECT_GT(stage.stats().wheel_samples, 100u);
  EXPECT_GT(stage.stats().imu_samples, 100u);
  EXPECT_EQ(stage.decoder_stats()->unknown_id, 0u);
  ASSERT_GE(T_odom_base.size(), 30u);
  // The robot drove ~1.5 m and turned ~2 rad (see the synthesiser round-trip test): the odometry poses at the
  // scan stamps follow it, and de-skew moved points of the turning robot by centimetres.
  const Pose2D motion = T_odom_base.front().inverse() * T_odom_base.back();
  EXPECT_GT(motion.translation().norm(), 0.5);
  EXPECT_GT(std::abs(motion.yaw()), 0.5);
  ASSERT_GT(deskew_shifts_m.size(), 1000u);
  std::sort(deskew_shifts_m.begin(), deskew_shifts_m.end());
  const double p50_m = deskew_shifts_m[deskew_shifts_m.size() / 2];
  const double p90_m = deskew_shifts_m[deskew_shifts_m.size() * 9 / 10];
  std::printf("de-skew shift of the ranges: p50 %.4f m, p90 %.4f m\n", p50_m, p90_m);
  EXPECT_GT(p90_m, 0.01);
  EXPECT_LT(p50_m, 0.2);
}

TEST_F(SensorToScanSynthTest, OdometryIsExtrapolatedOnlyAShortWayPastTheNewestCanSample) {
  const std::vector<can::CanFrame> can_frames = ReadCan();
  ASSERT_FALSE(can_frames.empty());
  SensorToScanOptions options = RingSelection();
  options.max_extrapolation_s = 0.05;
  SensorToScan stage(options, &*can_);
  for (const can::CanFrame& frame : can_frames) stage.AddCanFrame(frame);
  const SensorTime last = can_frames.back().stamp;
  EXPECT_TRUE(stage.OdometryAt(last - std::chrono::milliseconds(100)));
  EXPECT_TRUE(stage.OdometryAt(last + std::chrono::milliseconds(30)));
  EXPECT_FALSE(stage.OdometryAt(last + std::chrono::milliseconds(200)));
  EXPECT_FALSE(stage.OdometryAt(can_frames.front().stamp - std::chrono::seconds(10)));
  EXPECT_GE(stage.stats().extrapolated_poses, 1u);
}

/// Projects every frame once `covered` says the odometry covers it (CAN fed up to then), and compares
/// each scan with the one made with half a second more CAN received first: the frames compared, the
/// largest differences of T_odom_base, and of the bins with a return in both scans those whose ranges
/// differ by more than 5 cm (a de-skew difference can move another return into a bin).
struct CoverComparison {
  std::size_t compared = 0;
  double max_yaw_rad = 0.0, max_xy_m = 0.0;
  std::size_t bins_both = 0, bins_differing = 0;
  std::uint64_t extrapolated_poses = 0;
};

CoverComparison CompareWithLaterCan(const SensorToScanOptions& options, const CanConfig& can,
                                    const std::vector<LidarFrame>& frames,
                                    const std::vector<can::CanFrame>& can_frames) {
  CoverComparison result;
  SensorToScan just_covered(options, &can);
  std::size_t next_can = 0;
  for (std::size_t f = 1; f < frames.size(); ++f) {
    const SensorTime last_point = just_covered.OdometryNeededUntil(frames[f]);
    EXPECT_GT(last_point, frames[f].stamp);
    while (next_can < can_frames.size() && !just_covered.OdometryCovers(last_point))
      just_covered.AddCanFrame(can_frames[next_can++]);
    if (next_can == can_frames.size()) break;
    EXPECT_TRUE(just_covered.OdometryCovers(last_point));
    // The same stream, with half a second more of CAN received before the frame.
    SensorToScan ahead(options, &can);
    for (const can::CanFrame& frame : can_frames) {
      if (frame.stamp > last_point + std::chrono::milliseconds(500)) break;
      ahead.AddCanFrame(frame);
    }
    ProjectedScan a, b;
    const bool made = just_covered.AddLidarFrame(frames[f], &a);
    EXPECT_EQ(made, ahead.AddLidarFrame(frames[f], &b));
    if (!made) continue;
    EXPECT_TRUE(a.T_odom_base && b.T_odom_base);
    if (!a.T_odom_base || !b.T_odom_base) continue;
    EXPECT_EQ(a.scan.stamp, b.scan.stamp);
    const Pose2D d = b.T_odom_base->inverse() * *a.T_odom_base;
    result.max_xy_m = std::max(result.max_xy_m, std::hypot(d.x(), d.y()));
    result.max_yaw_rad = std::max(result.max_yaw_rad, std::abs(d.yaw()));
    EXPECT_EQ(a.scan.ranges_m.size(), b.scan.ranges_m.size());
    for (std::size_t i = 0; i < std::min(a.scan.ranges_m.size(), b.scan.ranges_m.size()); ++i) {
      const double ra = a.scan.ranges_m[i], rb = b.scan.ranges_m[i];
      if (ra >= a.scan.range_max_m || rb >= b.scan.range_max_m) continue;
      ++result.bins_both;
      if (std::abs(ra - rb) > 0.05) ++result.bins_differing;
    }
    ++result.compared;
  }
  result.extrapolated_poses = just_covered.stats().extrapolated_poses;
  return result;
}

TEST_F(SensorToScanSynthTest, AFrameCoveredByTheOdometryGivesTheSameScanWhateverCanCameLater) {
  // With odometry_slack_s 0, the rule the daemon's OdometryWaitBuffer and wsdf-offline follow: project a
  // frame once the odometry reaches its last point. Then CAN frames received later (a LiDAR packet
  // delayed, a CAN burst) do not change the scan: de-skew and T_odom_base are interpolated, never
  // extrapolated.
  SensorToScanOptions options = RingSelection();
  options.odometry_slack_s = 0.0;
  const CoverComparison c = CompareWithLaterCan(
      options, *can_, ReadFrames(request_.pcap, robosense::RoboSenseModel::kRs16), ReadCan());
  EXPECT_EQ(c.extrapolated_poses, 0u);
  EXPECT_GE(c.compared, 20u);
  EXPECT_EQ(c.max_xy_m, 0.0);
  EXPECT_EQ(c.max_yaw_rad, 0.0);
  EXPECT_GT(c.bins_both, 1000u);
  EXPECT_EQ(c.bins_differing, 0u);
}

TEST_F(SensorToScanSynthTest, ASlackOfOnePeriodExtrapolatesAtMostOnePeriodAndChangesTheScanByLittle) {
  // A slack of 12 ms (one 100 Hz period plus a margin; the default is 0): a frame is projected once the
  // newest wheel sample is at most that far before its last point, without waiting for the next 100 Hz
  // sample. What CAN comes later changes the scan by the error of a constant-velocity extrapolation over < 12
  // ms, here in a turn of the robot (scans 55..74) whose synthesised wheel speeds step where the CARMEN
  // odometry does (measured: 0.8 mm, 0.36 deg at the scan's last point; 0.5 % of the bins).
  SensorToScanOptions options = RingSelection();
  options.odometry_slack_s = 0.012;
  const CoverComparison c = CompareWithLaterCan(
      options, *can_, ReadFrames(request_.pcap, robosense::RoboSenseModel::kRs16), ReadCan());
  std::printf(
      "compared %zu, extrapolated %llu poses; largest differences %.6f m, %.4f deg; bins %zu of %zu\n",
      c.compared, static_cast<unsigned long long>(c.extrapolated_poses), c.max_xy_m,
      c.max_yaw_rad * 180.0 / std::numbers::pi, c.bins_differing, c.bins_both);
  EXPECT_GE(c.compared, 20u);
  EXPECT_GT(c.extrapolated_poses, 0u);  // It did not wait: the last points' poses were extrapolated.
  EXPECT_LT(c.max_xy_m, 0.005);
  EXPECT_LT(c.max_yaw_rad, 0.5 * std::numbers::pi / 180.0);
  EXPECT_GT(c.bins_both, 1000u);
  EXPECT_LT(static_cast<double>(c.bins_differing), 0.02 * static_cast<double>(c.bins_both));
}

}  // namespace
}  // namespace wsdf::runtime
