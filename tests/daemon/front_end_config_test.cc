#include "daemon/front_end_config.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace wsdf {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

TEST(FrontEndConfig, ShippedConfigParsesAndEqualsTheBuiltInDefaults) {
  FrontEndOptions options;
  options.kind = FrontEndKind::kHectorGn;  // the file must set it back
  options.wsdf_lm.map.resolution_m = 0.5;
  options.rotation_hypotheses_rad = {1.0};
  const auto errors =
      LoadFrontEndOptionsFile(WSDF_SOURCE_DIR "/config/wsdf.yaml", {"slam", "localisation"}, &options);
  ASSERT_THAT(errors, IsEmpty());
  const FrontEndOptions defaults;
  EXPECT_EQ(options.kind, defaults.kind);
  EXPECT_DOUBLE_EQ(options.wsdf_lm.map.resolution_m, defaults.wsdf_lm.map.resolution_m);
  EXPECT_EQ(options.wsdf_lm.map.update_radius_cells, defaults.wsdf_lm.map.update_radius_cells);
  EXPECT_DOUBLE_EQ(options.wsdf_lm.map.weight.skip_ratio, defaults.wsdf_lm.map.weight.skip_ratio);
  EXPECT_EQ(options.wsdf_lm.lm.max_iterations, defaults.wsdf_lm.lm.max_iterations);
  EXPECT_DOUBLE_EQ(options.wsdf_lm.lm.step_tolerance, defaults.wsdf_lm.lm.step_tolerance);
  EXPECT_NEAR(options.motion_filter.min_angle_rad, defaults.motion_filter.min_angle_rad, 1e-9);
  EXPECT_NEAR(options.max_correction_rad, defaults.max_correction_rad, 1e-4);
  EXPECT_NEAR(options.hector_gn.gn.max_rotation_step_rad, defaults.hector_gn.gn.max_rotation_step_rad, 1e-4);
  EXPECT_NEAR(options.alternative_min_difference_rad, defaults.alternative_min_difference_rad, 1e-4);
  EXPECT_DOUBLE_EQ(options.odometry_prior_sigma_m, defaults.odometry_prior_sigma_m);
  EXPECT_NEAR(options.odometry_prior_sigma_rad, defaults.odometry_prior_sigma_rad, 1e-4);
  EXPECT_DOUBLE_EQ(options.match_prior_translation_weight, defaults.match_prior_translation_weight);
  EXPECT_DOUBLE_EQ(options.match_prior_rotation_weight, defaults.match_prior_rotation_weight);
  EXPECT_DOUBLE_EQ(options.match_prior_rotation_falloff_m, defaults.match_prior_rotation_falloff_m);
  EXPECT_EQ(options.try_alternative_predictions, defaults.try_alternative_predictions);
  ASSERT_EQ(options.rotation_hypotheses_rad.size(), defaults.rotation_hypotheses_rad.size());
  for (std::size_t i = 0; i < defaults.rotation_hypotheses_rad.size(); ++i)
    EXPECT_NEAR(options.rotation_hypotheses_rad[i], defaults.rotation_hypotheses_rad[i], 1e-9);
  EXPECT_DOUBLE_EQ(options.rotation_hypotheses_min_motion_m, defaults.rotation_hypotheses_min_motion_m);
  EXPECT_NEAR(options.rotation_hypotheses_min_motion_rad, defaults.rotation_hypotheses_min_motion_rad, 1e-5);
  EXPECT_DOUBLE_EQ(options.no_motion_max_odometry_step_m, defaults.no_motion_max_odometry_step_m);
  EXPECT_DOUBLE_EQ(options.wide_search.min_motion_m, defaults.wide_search.min_motion_m);
  EXPECT_DOUBLE_EQ(options.wide_search.min_score, defaults.wide_search.min_score);
  EXPECT_DOUBLE_EQ(options.wide_search.window_base_m, defaults.wide_search.window_base_m);
  EXPECT_DOUBLE_EQ(options.wide_search.window_per_m, defaults.wide_search.window_per_m);
  EXPECT_DOUBLE_EQ(options.wide_search.max_window_m, defaults.wide_search.max_window_m);
  EXPECT_NEAR(options.wide_search.window_rad, defaults.wide_search.window_rad, 1e-9);
  const OdometryCalibrationOptions& c = options.odometry_calibration;
  const OdometryCalibrationOptions& dc = defaults.odometry_calibration;
  EXPECT_EQ(c.enabled, dc.enabled);
  EXPECT_DOUBLE_EQ(c.min_distance_m, dc.min_distance_m);
  EXPECT_DOUBLE_EQ(c.min_step_m, dc.min_step_m);
  EXPECT_DOUBLE_EQ(c.max_translation_residual_m, dc.max_translation_residual_m);
  EXPECT_NEAR(c.max_rotation_residual_rad, dc.max_rotation_residual_rad, 1e-9);
  EXPECT_DOUBLE_EQ(c.max_along_track_sigma_ratio, dc.max_along_track_sigma_ratio);
  EXPECT_DOUBLE_EQ(c.max_scale_correction, dc.max_scale_correction);
  EXPECT_NEAR(c.max_heading_bias_rad_per_m, dc.max_heading_bias_rad_per_m, 1e-9);
  EXPECT_DOUBLE_EQ(c.max_rotation_scale_correction, dc.max_rotation_scale_correction);
}

TEST(FrontEndConfig, ReadsTheOdometryCalibrationAndRefusesBadValuesByName) {
  FrontEndOptions options;
  ASSERT_THAT(
      ReadFrontEndOptions(
          YAML::Load(
              "odometry_calibration: {enabled: true, min_distance_m: 5, max_heading_bias_deg_per_m: 4}"),
          &options),
      IsEmpty());
  EXPECT_TRUE(options.odometry_calibration.enabled);
  EXPECT_DOUBLE_EQ(options.odometry_calibration.min_distance_m, 5.0);
  EXPECT_NEAR(options.odometry_calibration.max_heading_bias_rad_per_m, 4.0 * 3.14159265358979 / 180.0, 1e-9);
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("odometry_calibration: {max_scale_correction: 1.5}"), &options),
              ElementsAre("front_end: odometry_calibration: max_scale_correction must be in [0, 1)"));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("odometry_calibration: {enabled: sometimes}"), &options),
              ElementsAre(::testing::HasSubstr("front_end.odometry_calibration.enabled")));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("odometry_calibration: {scale: 1.02}"), &options),
              ElementsAre("front_end.odometry_calibration.scale: unknown key"));
}

TEST(FrontEndConfig, ReadsRotationHypothesesInDegreesAndAnEmptyListTurnsThemOff) {
  FrontEndOptions options;
  ASSERT_THAT(ReadFrontEndOptions(YAML::Load("rotation_hypotheses_deg: [5, 15.5, 30]"), &options), IsEmpty());
  ASSERT_EQ(options.rotation_hypotheses_rad.size(), 3u);
  EXPECT_NEAR(options.rotation_hypotheses_rad[1], 15.5 * 3.14159265358979 / 180.0, 1e-9);
  ASSERT_THAT(ReadFrontEndOptions(YAML::Load("rotation_hypotheses_deg: []"), &options), IsEmpty());
  EXPECT_THAT(options.rotation_hypotheses_rad, IsEmpty());
  FrontEndOptions fresh;
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("rotation_hypotheses_deg: 10"), &fresh),
              ElementsAre("front_end.rotation_hypotheses_deg: expected a list of numbers (degrees)"));
  FrontEndOptions other;
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("rotation_hypotheses_deg: [200]"), &other),
              ElementsAre("front_end: rotation_hypotheses must be in (0, 180) degrees"));
}

TEST(FrontEndConfig, ReadsOverridesAndAngleUnits) {
  FrontEndOptions options;
  const auto errors = ReadFrontEndOptions(
      YAML::Load("kind: hector-gn\nsensor_pose: {x_m: 0.2, yaw_deg: 180}\n"
                 "wsdf_lm: {lm: {loss: {kind: cauchy, scale: 0.05}}}\nhector_gn: {levels: 2}"),
      &options);
  ASSERT_THAT(errors, IsEmpty());
  EXPECT_EQ(options.kind, FrontEndKind::kHectorGn);
  EXPECT_DOUBLE_EQ(options.T_base_sensor.x(), 0.2);
  EXPECT_NEAR(std::abs(options.T_base_sensor.yaw()), 3.14159265, 1e-6);
  EXPECT_EQ(options.wsdf_lm.lm.loss.kind, RobustLoss::Kind::kCauchy);
  EXPECT_EQ(options.hector_gn.levels, 2);
}

TEST(FrontEndConfig, RejectsUnknownKeysBadValuesAndInvalidOptions) {
  FrontEndOptions options;
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("kind: gmapping"), &options),
              ElementsAre("front_end.kind: expected wsdf-lm or hector-gn"));
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("wsdf_lm: {map: {resolutoin_m: 0.1}}"), &options),
              ElementsAre("front_end.wsdf_lm.map.resolutoin_m: unknown key"));
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("wsdf_lm: {map: {resolution_m: -1}}"), &options),
              ElementsAre("front_end: wsdf.resolution_m must be > 0"));
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("wsdf_lm: {lm: {loss: {kind: l1}}}"), &options),
              ElementsAre("front_end.wsdf_lm.lm.loss.kind: expected none, huber or cauchy"));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("match_prior_translation_weight: -0.01"), &options),
              ElementsAre("front_end: match_prior_translation_weight and match_prior_rotation_weight must be "
                          ">= 0"));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("match_prior_rotation_weight: [1]"), &options),
              ElementsAre(::testing::HasSubstr("front_end.match_prior_rotation_weight")));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("match_prior_rotation_falloff_m: -0.1"), &options),
              ElementsAre("front_end: match_prior_rotation_falloff_m must be >= 0"));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("match_prior_rotation_falloff_m: far"), &options),
              ElementsAre(::testing::HasSubstr("front_end.match_prior_rotation_falloff_m")));
}

TEST(FrontEndConfig, ReadsTheWideSearchAndRefusesBadValuesByName) {
  FrontEndOptions options;
  ASSERT_THAT(ReadFrontEndOptions(
                  YAML::Load("wide_search: {min_motion_m: 2.5, window_deg: 30, min_score: 0.2}"), &options),
              IsEmpty());
  EXPECT_DOUBLE_EQ(options.wide_search.min_motion_m, 2.5);
  EXPECT_NEAR(options.wide_search.window_rad, 30.0 * 3.14159265358979 / 180.0, 1e-9);
  EXPECT_DOUBLE_EQ(options.wide_search.min_score, 0.2);
  ASSERT_THAT(ReadFrontEndOptions(YAML::Load("wide_search: {min_motion_m: 0}"), &options), IsEmpty());
  EXPECT_FALSE(options.wide_search.enabled());
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("wide_search: {min_motion_m: -1}"), &options),
              ElementsAre("front_end: wide_search.min_motion_m must be >= 0"));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("wide_search: {min_score: 0}"), &options),
              ElementsAre("front_end: wide_search.min_score must be in (0, 1]"));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("wide_search: {window_per_m: far}"), &options),
              ElementsAre(::testing::HasSubstr("front_end.wide_search.window_per_m")));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("no_motion_max_odometry_step_m: -1"), &options),
              ElementsAre("front_end: no_motion_max_odometry_step_m must be >= 0"));
  options = FrontEndOptions{};
  EXPECT_THAT(ReadFrontEndOptions(YAML::Load("wide_search: {window_m: 2}"), &options),
              ElementsAre("front_end.wide_search.window_m: unknown key"));
}

TEST(FrontEndConfig, FileErrorsNameTheFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "wsdf_front_end_config_test.yaml";
  {
    std::ofstream out(path);
    out << "front_end: {kind: wsdf-lm\n";  // unterminated flow mapping
  }
  FrontEndOptions options;
  auto errors = LoadFrontEndOptionsFile(path.string(), {}, &options);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0], HasSubstr(path.string()));
  {
    std::ofstream out(path);
    out << "front_end: {}\nbackend: {}\n";
  }
  errors = LoadFrontEndOptionsFile(path.string(), {}, &options);
  EXPECT_THAT(errors, ElementsAre(path.string() + ": backend: unknown section"));
  EXPECT_THAT(LoadFrontEndOptionsFile(path.string(), {"backend"}, &options), IsEmpty());
  EXPECT_FALSE(LoadFrontEndOptionsFile("/nonexistent/wsdf.yaml", {}, &options).empty());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wsdf
