#include "daemon/config/can_config_loader.h"

#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "drivers/can/can_message_decoder.h"
#include "drivers/can/candump_log_reader.h"

namespace wsdf {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// A minimal valid document; tests append or replace parts.
const std::string kMinimal = R"(
messages:
  - name: gyro
    id: 0x310
    length: 2
    signals:
      - {name: yaw_rate, start_bit: 0, length: 16, signed: true, factor: 0.001, unit: rad/s,
         target: imu.angular_velocity.z}
)";

std::string Errors(const std::vector<std::string>& errors) {
  std::string text;
  for (const std::string& error : errors) text += error + "\n";
  return text;
}

/// Parses `yaml`, expecting failure, and returns all error messages joined.
std::string ParseError(const std::string& yaml) {
  std::vector<std::string> errors;
  EXPECT_FALSE(ParseCanConfig(yaml, &errors).has_value()) << yaml;
  EXPECT_FALSE(errors.empty());
  return Errors(errors);
}

TEST(CanConfigLoaderTest, EveryShippedConfigFileParses) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(WSDF_CONFIG_DIR) + "/can")) {
    if (entry.path().extension() != ".yaml") continue;
    std::vector<std::string> errors;
    EXPECT_TRUE(LoadCanConfig(entry.path(), &errors).has_value()) << entry.path() << "\n" << Errors(errors);
    ++files;
  }
  EXPECT_GE(files, 2);
}

TEST(CanConfigLoaderTest, ExampleDescribesThePapersRobot) {
  std::vector<std::string> errors;
  const std::optional<CanConfig> config =
      LoadCanConfig(std::string(WSDF_CONFIG_DIR) + "/can/example.yaml", &errors);
  ASSERT_TRUE(config.has_value()) << Errors(errors);
  EXPECT_EQ(config->wheel_odometry.kinematics, odometry::WheelKinematics::kAckermann);
  EXPECT_DOUBLE_EQ(config->wheel_odometry.ackermann.wheelbase_m, 0.9);
  EXPECT_NEAR(config->wheel_odometry.ackermann.max_steering_angle_rad, 35.0 * kDeg, 1e-12);
  EXPECT_EQ(config->socket.interface, "can0");
  ASSERT_NE(config->map.FindByName("imu_angular_rate"), nullptr);
  EXPECT_EQ(config->map.FindByName("imu_angular_rate")->id, 0x0CF02AE2u);
  EXPECT_EQ(config->map.FindByName("rear_wheel_speeds")->signals[0].byte_order, can::ByteOrder::kBigEndian);
  EXPECT_EQ(config->EffectiveSocketOptions().filters.size(), config->map.messages.size());
}

TEST(CanConfigLoaderTest, ExampleMapDecodesTheExampleLog) {
  std::vector<std::string> errors;
  const std::optional<CanConfig> config =
      LoadCanConfig(std::string(WSDF_CONFIG_DIR) + "/can/example.yaml", &errors);
  ASSERT_TRUE(config.has_value()) << Errors(errors);
  std::string error;
  auto reader = can::CandumpLogReader::Open(std::string(WSDF_TEST_DATA_DIR) + "/can/example.log", &error);
  ASSERT_NE(reader, nullptr) << error;
  can::CanMessageDecoder decoder(config->map);
  std::vector<can::CanMeasurement> decoded;
  while (auto record = reader->Next()) decoded.push_back(decoder.Decode(record->frame));
  ASSERT_EQ(decoded.size(), 5u);
  EXPECT_EQ(decoder.stats().imu, 3u);
  EXPECT_EQ(decoder.stats().wheel, 2u);
  const auto& accel = std::get<odometry::ImuMeasurement>(decoded[1]);
  EXPECT_NEAR(accel.linear_acceleration_m_s2->z(), 9.81, 1e-9);  // Raw 0x80D5 = 32981 -> 9.81 m/s^2.
  EXPECT_NEAR(accel.linear_acceleration_m_s2->x(), 0.0, 1e-9);
  const auto& speeds = std::get<odometry::WheelOdometryMeasurement>(decoded[2]);
  EXPECT_DOUBLE_EQ(*speeds.left_speed_m_s, 0.5);
  const auto& rate = std::get<odometry::ImuMeasurement>(decoded[4]);
  EXPECT_NEAR(rate.angular_velocity_rad_s->z(), 0.5 * kDeg, 1e-12);  // Raw 0x7D40 = 32064.
}

TEST(CanConfigLoaderTest, OmittedKeysKeepDefaults) {
  std::vector<std::string> errors;
  const std::optional<CanConfig> config = ParseCanConfig(kMinimal, &errors);
  ASSERT_TRUE(config.has_value()) << Errors(errors);
  const can::CanMessageSpec& gyro = config->map.messages.at(0);
  EXPECT_EQ(gyro.id, 0x310u);
  EXPECT_FALSE(gyro.extended);
  EXPECT_DOUBLE_EQ(gyro.timeout_s, can::CanMessageSpec{}.timeout_s);
  EXPECT_EQ(gyro.signals.at(0).byte_order, can::ByteOrder::kLittleEndian);
  EXPECT_TRUE(gyro.signals.at(0).is_signed);
  EXPECT_EQ(config->socket.interface, "can0");
}

TEST(CanConfigLoaderTest, UnknownKeysAreErrorsWithTheirPath) {
  EXPECT_NE(ParseError(kMinimal + "colour: blue\n").find("colour: unknown key"), std::string::npos);
  EXPECT_NE(ParseError(kMinimal + "socket: {interfce: can1}\n").find("socket.interfce: unknown key"),
            std::string::npos);
  EXPECT_NE(ParseError(kMinimal + "odometry: {ticks: {bits: 3}}\n").find("odometry.ticks.bits: unknown key"),
            std::string::npos);
  std::string typo = kMinimal;
  typo.replace(typo.find("signed: true"), 12, "sign: true");
  EXPECT_NE(ParseError(typo).find("messages[0].signals[0].sign: unknown key"), std::string::npos);
  std::string message_typo = kMinimal;
  message_typo.replace(message_typo.find("length: 2"), 9, "dlc: 2");
  EXPECT_NE(ParseError(message_typo).find("messages[0].dlc: unknown key"), std::string::npos);
}

TEST(CanConfigLoaderTest, WrongTypesAndValuesAreErrors) {
  auto replaced = [](const std::string& from, const std::string& to) {
    std::string text = kMinimal;
    text.replace(text.find(from), from.size(), to);
    return ParseError(text);
  };
  EXPECT_NE(replaced("id: 0x310", "id: twelve").find("messages[0].id: expected an integer"),
            std::string::npos);
  EXPECT_NE(replaced("id: 0x310", "id: 0x800").find("0x7FF"), std::string::npos);
  EXPECT_NE(replaced("length: 16,", "length: 65,").find("signals[0].length: expected 1..64"),
            std::string::npos);
  EXPECT_NE(replaced("start_bit: 0", "start_bit: 8").find("do not fit"), std::string::npos);
  EXPECT_NE(replaced("unit: rad/s", "unit: furlongs").find("does not suit"), std::string::npos);
  EXPECT_NE(replaced("imu.angular_velocity.z", "imu.spin").find("unknown target 'imu.spin'"),
            std::string::npos);
  EXPECT_NE(replaced("signed: true", "signed: maybe").find("expected true or false"), std::string::npos);
  EXPECT_NE(replaced("start_bit: 0,", "start_bit: 0, byte_order: middle,").find("byte_order"),
            std::string::npos);
  EXPECT_NE(replaced("name: yaw_rate, ", "").find("signals[0].name: required"), std::string::npos);
  EXPECT_NE(ParseError(kMinimal + "odometry: {kinematics: tank}\n").find("odometry.kinematics"),
            std::string::npos);
  EXPECT_NE(ParseError(kMinimal + "odometry: {wheelbase_m: -1}\n").find("wheelbase_m"), std::string::npos);
  EXPECT_NE(
      ParseError(kMinimal + "odometry: {integrator: {imu_yaw_rate_weight: 2}}\n").find("imu_yaw_rate_weight"),
      std::string::npos);
}

TEST(CanConfigLoaderTest, StructuralProblemsAreErrors) {
  EXPECT_NE(ParseError("").find("mapping"), std::string::npos);
  EXPECT_NE(ParseError("- 1\n- 2\n").find("mapping"), std::string::npos);
  EXPECT_NE(ParseError("socket: {}\n").find("messages: required list is missing"), std::string::npos);
  EXPECT_NE(ParseError("messages: {a: 1}\n").find("messages: expected a list"), std::string::npos);
  EXPECT_NE(ParseError("messages: []\n").find("no messages"), std::string::npos);
  EXPECT_NE(ParseError("messages: [{name: m, id: 1}]\n").find("messages[0].signals: required list"),
            std::string::npos);
  EXPECT_NE(ParseError("messages: [{name: m, id: 1, signals: [7]}]\n").find("expected a mapping"),
            std::string::npos);
  EXPECT_NE(
      ParseError(kMinimal + kMinimal.substr(kMinimal.find("  - name"))).find("id used by another message"),
      std::string::npos);
  EXPECT_NE(ParseError("messages: [unclosed\n").find("YAML"), std::string::npos);
}

TEST(CanConfigLoaderTest, MissingFileIsAnError) {
  std::vector<std::string> errors;
  EXPECT_FALSE(LoadCanConfig("/nonexistent/can.yaml", &errors).has_value());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace wsdf
