#include "core/scan_projection/sensor_mount.h"

#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(SensorMountTest, DefaultIsIdentity) {
  EXPECT_TRUE(SensorMount{}.T_base_sensor().isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(SensorMount{}.Validate(), "");
}

TEST(SensorMountTest, TranslationAndYawMapSensorPointsToBase) {
  SensorMount mount;
  mount.x_m = 0.3;
  mount.z_m = 1.2;
  mount.yaw_rad = std::numbers::pi / 2;
  const Eigen::Vector3d p_base = mount.T_base_sensor() * Eigen::Vector3d(2.0, 0.0, 0.0);
  EXPECT_NEAR(p_base.x(), 0.3, 1e-12);
  EXPECT_NEAR(p_base.y(), 2.0, 1e-12);
  EXPECT_NEAR(p_base.z(), 1.2, 1e-12);
}

TEST(SensorMountTest, PositivePitchTiltsTheForwardAxisDown) {
  SensorMount mount;
  mount.pitch_rad = 0.1;  // REP 103: positive pitch about y turns x towards -z.
  const Eigen::Vector3d p_base = mount.T_base_sensor() * Eigen::Vector3d(10.0, 0.0, 0.0);
  EXPECT_NEAR(p_base.z(), -10.0 * std::sin(0.1), 1e-9);
}

TEST(SensorMountTest, RollTurnsTheLeftAxisUp) {
  SensorMount mount;
  mount.roll_rad = std::numbers::pi / 2;
  const Eigen::Vector3d p_base = mount.T_base_sensor() * Eigen::Vector3d(0.0, 1.0, 0.0);
  EXPECT_NEAR(p_base.z(), 1.0, 1e-12);
}

TEST(SensorMountTest, RejectsNonFiniteAndAbsurdValues) {
  SensorMount mount;
  mount.z_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(mount.Validate(), "");
  mount = SensorMount{};
  mount.x_m = 150.0;
  EXPECT_NE(mount.Validate(), "");
  mount = SensorMount{};
  mount.yaw_rad = 7.0;
  EXPECT_NE(mount.Validate(), "");
  mount = SensorMount{};
  mount.roll_rad = std::numeric_limits<double>::infinity();
  EXPECT_NE(mount.Validate(), "");
}

}  // namespace
}  // namespace wsdf
