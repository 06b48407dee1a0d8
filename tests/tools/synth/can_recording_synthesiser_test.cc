#include "tools/synth/can_recording_synthesiser.h"

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "daemon/config/can_config_loader.h"
#include "drivers/can/can_message_decoder.h"
#include "drivers/can/candump_log_reader.h"

namespace wsdf::synth {
namespace {

const std::filesystem::path kCanMap = std::filesystem::path(WSDF_SOURCE_DIR) / "config/can/example.yaml";

CanConfig ExampleConfig() {
  std::vector<std::string> errors;
  const std::optional<CanConfig> config = LoadCanConfig(kCanMap, &errors);
  EXPECT_TRUE(config.has_value());
  return config.value_or(CanConfig{});
}

SensorTime At(double s) { return SensorTimeFromSeconds(1000.0 + s); }

TEST(CanRecordingSynthesiserTest, SendsEveryMessageAtItsDocumentedRate) {
  CanRecordingSynthesiser synth(ExampleConfig(), CanSynthOptions{});
  const CarmenMotionProfile profile({{At(0.0), Pose2D(0, 0, 0)}, {At(1.0), Pose2D(1.0, 0.0, 0.1)}});
  std::string error;
  const std::optional<std::string> text = synth.Synthesise(profile, &error);
  ASSERT_TRUE(text) << error;
  // Over [0, 1] s inclusive: IMU rate and acceleration at 100 Hz, slope at 10 Hz; wheels 100 Hz, steering 50
  // Hz.
  EXPECT_EQ(synth.stats().imu_frames, 101u + 101u + 11u);
  EXPECT_EQ(synth.stats().wheel_frames, 101u + 51u);
  std::istringstream input(*text);
  can::CandumpLogReader reader(input, "synth");
  std::size_t records = 0;
  SensorTime previous{};
  while (const auto record = reader.Next()) {
    EXPECT_GE(record->frame.stamp, previous);
    previous = record->frame.stamp;
    ++records;
  }
  EXPECT_EQ(reader.stats().errors, 0u);
  EXPECT_EQ(records, synth.stats().imu_frames + synth.stats().wheel_frames);
}

TEST(CanRecordingSynthesiserTest, EmptyProfileIsAnError) {
  CanRecordingSynthesiser synth(ExampleConfig(), CanSynthOptions{});
  std::string error;
  EXPECT_FALSE(synth.Synthesise(CarmenMotionProfile({}), &error));
  EXPECT_NE(error, "");
}

TEST(CanRecordingSynthesiserTest, YawRateBeyondTheSignalRangeSaturatesAndIsCounted) {
  CanRecordingSynthesiser synth(ExampleConfig(), CanSynthOptions{});
  // 3 rad in 0.5 s = 344 deg/s: beyond the J1939 angular rate's -250..262 deg/s.
  const CarmenMotionProfile profile({{At(0.0), Pose2D(0, 0, 0)}, {At(0.5), Pose2D(0, 0, 3.0)}});
  std::string error;
  const std::optional<std::string> text = synth.Synthesise(profile, &error);
  ASSERT_TRUE(text) << error;
  const CanSynthStats& stats = synth.stats();
  // Every 100 Hz angular-rate frame after the first (whose mean period reaches before the profile) clips.
  EXPECT_GE(stats.saturated_samples.at("imu_angular_rate.rate_z"), 49u);
  EXPECT_EQ(stats.saturated_frames, stats.saturated_samples.at("imu_angular_rate.rate_z"));
  EXPECT_EQ(stats.saturated_samples.size(), 1u);  // Wheel speeds ±0.9 m/s and steering stay in range.
  EXPECT_LE(stats.first_saturated_stamp, At(0.01));
  // The decoded rate is the end of the range, as the sensor would report it.
  std::istringstream input(*text);
  can::CandumpLogReader reader(input, "synth");
  can::CanMessageDecoder decoder(ExampleConfig().map);
  double max_rate_deg_s = 0.0;
  while (const auto record = reader.Next()) {
    const can::CanMeasurement decoded = decoder.Decode(record->frame);
    if (const auto* imu = std::get_if<odometry::ImuMeasurement>(&decoded)) {
      if (imu->angular_velocity_rad_s) {
        max_rate_deg_s =
            std::max(max_rate_deg_s, (*imu->angular_velocity_rad_s).z() * 180.0 / std::numbers::pi);
      }
    }
  }
  EXPECT_NEAR(max_rate_deg_s, 65535.0 / 128.0 - 250.0, 1e-6);
}

TEST(CanSynthOptionsTest, RejectsBadValues) {
  CanSynthOptions options;
  EXPECT_EQ(options.Validate(), "");
  options.interface = "";
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.periods_per_timeout = 0.5;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.gravity_m_s2 = -1.0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf::synth
