// The recording synthesiser, end to end: a capture and a CAN log synthesised from real CARMEN scans and
// odometry are read back through the same paths the daemon uses (pcap source + RoboSense driver + scan
// projection; candump reader + CAN map decoder + wheel model + odometry integrator).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "core/odometry/odometry_integrator.h"
#include "core/odometry/wheel_odometry_model.h"
#include "core/scan_projection/scan_projector.h"
#include "daemon/config/can_config_loader.h"
#include "drivers/can/can_message_decoder.h"
#include "drivers/can/candump_log_reader.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "drivers/robosense/pcap_packet_source.h"
#include "drivers/robosense/robosense_driver.h"
#include "tools/synth/recording_synthesis.h"

namespace wsdf::synth {
namespace {

// The robot stands still for the log's first 50 scans; scans 55..74 turn and drive (~1.5 m, ~2 rad).
constexpr std::size_t kFirstScan = 55;
constexpr std::size_t kScans = 20;
const std::filesystem::path kLog = std::filesystem::path(WSDF_TEST_DATA_DIR) / "carmen/mit-csail.clf";
const std::filesystem::path kCanMap = std::filesystem::path(WSDF_SOURCE_DIR) / "config/can/example.yaml";

class SynthRoundTripTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wsdf_synth_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    request_.carmen_log = kLog;
    request_.pcap = dir_ / "synth.pcap";
    request_.candump = dir_ / "synth.log";
    request_.can_map = kCanMap;
    request_.first_scan = kFirstScan;
    request_.max_scans = kScans;
    carmen::CarmenLog log = carmen::ReadCarmenLog(kLog);
    log.scans.erase(log.scans.begin(), log.scans.begin() + kFirstScan);
    log.scans.resize(kScans);
    scans_ = std::move(log.scans);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void Synthesise() {
    SynthesisReport report;
    std::string error;
    ASSERT_TRUE(SynthesiseRecording(request_, &report, &error)) << error;
    ASSERT_EQ(report.scans_used, kScans);
  }

  /// The CARMEN scan the synthesiser shows in the rotation that starts at `frame_start`.
  const carmen::CarmenScan& ScanOfRotation(SensorTime frame_start) const {
    const SensorTime end = frame_start + SensorDuration(60'000'000'000 / request_.lidar.rpm);
    return *std::min_element(scans_.begin(), scans_.end(), [&](const auto& a, const auto& b) {
      return std::abs(ToSeconds(a.scan.stamp - end)) < std::abs(ToSeconds(b.scan.stamp - end));
    });
  }

  std::vector<LidarFrame> ReadFrames() {
    std::vector<LidarFrame> frames;
    robosense::RoboSenseDriver driver(robosense::RoboSenseDriverOptions{},
                                      [&](LidarFrame&& frame) { frames.push_back(std::move(frame)); });
    PcapSourceOptions source_options;
    source_options.rate = 0.0;
    std::string error;
    auto source = PcapPacketSource::Open(request_.pcap.string(), source_options, &error);
    EXPECT_NE(source, nullptr) << error;
    if (!source) return frames;
    EXPECT_EQ(source->Run([&](SensorTime t, std::uint16_t port, std::span<const std::uint8_t> payload) {
      driver.OnPacket(port, payload, t);
    }),
              "");
    driver.Flush();
    EXPECT_EQ(driver.stats().msop_wrong_header + driver.stats().difop_rejected, 0u);
    EXPECT_GT(driver.stats().difop_packets, 0u);
    return frames;
  }

  std::filesystem::path dir_;
  SynthesisRequest request_;
  std::vector<carmen::CarmenScan> scans_;
};

ScanProjectionOptions RingSelection(double mount_height_m) {
  ScanProjectionOptions options;
  options.mode = ProjectionMode::kRingSelection;
  options.rings = {7, 8};  // The RS-16's -1° and +1° lasers.
  options.beams = 720;     // 0.5°: bin centres at -180° + k·0.5° coincide with the CARMEN beams.
  options.max_range_m = 81.0;
  options.mount.z_m = mount_height_m;
  return options;
}

TEST_F(SynthRoundTripTest, RingSelectionRecoversTheCarmenRangesWithinTheDistanceResolution) {
  Synthesise();
  const std::vector<LidarFrame> frames = ReadFrames();
  ASSERT_GE(frames.size(), 40u);  // ~4.2 s at 10 Hz.
  const ScanProjector projector(RingSelection(request_.lidar.world.mount_height_m));
  std::size_t compared = 0, carmen_returns = 0, extra_returns = 0;
  for (const LidarFrame& frame : frames) {
    std::vector<TimedPoint3d> points;
    ToTimedPoints(std::span<const LidarPoint>(frame.points), &points);
    const LaserScan scan = projector.Project(points, frame.stamp, nullptr, nullptr);
    const LaserScan& truth = ScanOfRotation(frame.stamp).scan;
    std::vector<bool> in_fov(scan.ranges_m.size(), false);
    for (std::size_t i = 0; i < truth.ranges_m.size(); ++i) {
      const double angle_deg = (truth.angle_min_rad + static_cast<double>(i) * truth.angle_increment_rad) *
                               180.0 / std::numbers::pi;
      const auto bin = static_cast<std::size_t>(std::lround((angle_deg + 180.0) / 0.5)) % 720;
      in_fov[bin] = true;
      const float expected = truth.ranges_m[i];
      const bool has_truth = expected >= 0.5f && double{expected} < truth.range_max_m;
      const bool has_projection = double{scan.ranges_m[bin]} < scan.range_max_m;
      carmen_returns += has_truth ? 1 : 0;
      if (has_truth && has_projection) {
        EXPECT_NEAR(scan.ranges_m[bin], expected, 0.005) << "beam " << i << " of frame " << frame.sequence;
        ++compared;
      }
      extra_returns += !has_truth && has_projection ? 1 : 0;
    }
    for (std::size_t bin = 0; bin < in_fov.size(); ++bin) {
      if (!in_fov[bin]) {
        EXPECT_GE(double{scan.ranges_m[bin]}, scan.range_max_m) << "bin " << bin;
      }
    }
  }
  EXPECT_EQ(extra_returns, 0u);
  // Every CARMEN return comes back except at the partial last frame.
  EXPECT_GE(static_cast<double>(compared), 0.97 * static_cast<double>(carmen_returns));
}

TEST_F(SynthRoundTripTest, HeightBandSeesTheWallsButNotFloorOrCeiling) {
  Synthesise();
  const std::vector<LidarFrame> frames = ReadFrames();
  ASSERT_FALSE(frames.empty());
  ScanProjectionOptions options = RingSelection(request_.lidar.world.mount_height_m);
  options.mode = ProjectionMode::kHeightBand;
  options.z_min_m = 0.1;
  options.z_max_m = 2.5;
  const ScanProjector projector(options);
  std::vector<TimedPoint3d> points;
  ToTimedPoints(std::span<const LidarPoint>(frames[1].points), &points);
  ScanProjectionStats stats;
  projector.Project(points, frames[1].stamp, nullptr, &stats);
  EXPECT_GT(stats.dropped_by_band, 0u);  // floor (z = 0) and ceiling (z = 3 m) returns
  EXPECT_GT(stats.binned, 1000u);
}

TEST_F(SynthRoundTripTest, CanLogIntegratesToTheCarmenOdometry) {
  Synthesise();
  std::vector<std::string> errors;
  const std::optional<CanConfig> config = LoadCanConfig(kCanMap, &errors);
  ASSERT_TRUE(config) << errors.front();
  std::string error;
  auto reader = can::CandumpLogReader::Open(request_.candump, &error);
  ASSERT_NE(reader, nullptr) << error;
  can::CanMessageDecoder decoder(config->map);
  odometry::WheelOdometryModel wheels(config->wheel_odometry);
  odometry::OdometryIntegrator integrator(config->integrator);
  while (const auto record = reader->Next()) {
    const can::CanMeasurement m = decoder.Decode(record->frame);
    if (const auto* imu = std::get_if<odometry::ImuMeasurement>(&m)) integrator.AddImu(*imu);
    if (const auto* wheel = std::get_if<odometry::WheelOdometryMeasurement>(&m)) {
      if (const auto velocity = wheels.Update(*wheel)) integrator.AddWheelVelocity(wheel->stamp, *velocity);
    }
  }
  EXPECT_EQ(reader->stats().errors, 0u);
  EXPECT_EQ(decoder.stats().unknown_id + decoder.stats().bad_length, 0u);
  EXPECT_GT(integrator.stats().imu_fused_steps, 300u);
  const Pose2D T_odom0 = *scans_.front().odometry_pose;
  std::vector<StampedOdometry> logged;
  for (const auto& scan : scans_) logged.push_back({scan.scan.stamp, *scan.odometry_pose});
  const CarmenMotionProfile profile(logged);
  double travelled_m = 0.0, turned_rad = 0.0;
  for (std::size_t i = 1; i + 1 < kScans; ++i) {
    const Pose2D expected = T_odom0.inverse() * *scans_[i].odometry_pose;
    const std::optional<Pose2D> actual = integrator.PoseAt(scans_[i].scan.stamp);
    ASSERT_TRUE(actual) << "scan " << i;
    const Pose2D synthesised = T_odom0.inverse() * profile.PoseAt(scans_[i].scan.stamp);
    // The decode path reproduces the synthesised motion to millimetres (measured: <= 2.6 mm)...
    EXPECT_LT((actual->translation() - synthesised.translation()).norm(), 0.01) << "scan " << i;
    EXPECT_LT(std::abs(NormalizeAngle(actual->yaw() - synthesised.yaw())), 0.3 * std::numbers::pi / 180.0)
        << "scan " << i;
    // ...and the log's odometry to a few cm: the no-slip arcs cannot follow the small sideways parts of
    // the logged steps (measured: <= 3.9 cm after 1.5 m and 2 rad).
    EXPECT_LT((actual->translation() - expected.translation()).norm(), 0.05) << "scan " << i;
    EXPECT_LT(std::abs(NormalizeAngle(actual->yaw() - expected.yaw())), 0.3 * std::numbers::pi / 180.0)
        << "scan " << i;
    travelled_m = expected.translation().norm();
    turned_rad = std::max(turned_rad, std::abs(expected.yaw()));
  }
  EXPECT_GT(travelled_m, 0.5);  // The comparison is not trivial: the robot moved and turned.
  EXPECT_GT(turned_rad, 0.5);
}

}  // namespace
}  // namespace wsdf::synth
