#include "daemon/localisation_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "daemon/slam_config.h"

namespace wsdf {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr double kDegTolerance = 1e-5;  // radians: the file's degrees have three decimals

TEST(LocalisationConfig, ShippedConfigParsesAndEqualsTheBuiltInDefaults) {
  LocalisationConfig config;
  config.localiser.min_score = 0.9;  // the file must set them back
  config.localiser.relocalisation.window_yaw_rad = 0.1;
  config.appearance.window_scans = 20;
  config.appearance.relocaliser.accept_score = 0.7;
  config.appearance.relocaliser.whole_submap_candidates = 5;
  config.appearance.relocaliser.corroboration_min_score = 0.9;
  config.appearance.relocaliser.min_query_features = 7;
  SlamSystemOptions slam;
  ASSERT_THAT(LoadSlamOptionsFile(WSDF_SOURCE_DIR "/config/wsdf.yaml", {}, &slam, &config), IsEmpty());
  const LocalisationConfig d;
  const LocaliserOptions& l = config.localiser;
  EXPECT_EQ(l.submaps_per_scan, d.localiser.submaps_per_scan);
  EXPECT_DOUBLE_EQ(l.min_score, d.localiser.min_score);
  EXPECT_DOUBLE_EQ(l.max_correction_m, d.localiser.max_correction_m);
  EXPECT_NEAR(l.max_correction_rad, d.localiser.max_correction_rad, kDegTolerance);
  EXPECT_EQ(l.lost_after_scans, d.localiser.lost_after_scans);
  EXPECT_EQ(l.confirm_scans, d.localiser.confirm_scans);
  EXPECT_EQ(l.use_odometry, d.localiser.use_odometry);
  EXPECT_EQ(l.relocalisation_candidates_per_scan, d.localiser.relocalisation_candidates_per_scan);
  EXPECT_DOUBLE_EQ(l.relocalisation_search_distance_m, d.localiser.relocalisation_search_distance_m);
  EXPECT_DOUBLE_EQ(l.relocalisation.window_x_m, d.localiser.relocalisation.window_x_m);
  EXPECT_DOUBLE_EQ(l.relocalisation.window_y_m, d.localiser.relocalisation.window_y_m);
  EXPECT_NEAR(l.relocalisation.window_yaw_rad, d.localiser.relocalisation.window_yaw_rad, kDegTolerance);
  EXPECT_EQ(l.relocalisation.branch_and_bound_depth, d.localiser.relocalisation.branch_and_bound_depth);
  EXPECT_DOUBLE_EQ(l.relocalisation.min_score, d.localiser.relocalisation.min_score);
  EXPECT_DOUBLE_EQ(l.relocalisation.max_range_m, d.localiser.relocalisation.max_range_m);
  const BowRelocalisationOptions& a = config.appearance;
  EXPECT_EQ(a.window_scans, d.appearance.window_scans);
  EXPECT_EQ(a.min_window_scans, d.appearance.min_window_scans);
  EXPECT_DOUBLE_EQ(a.point_spacing_m, d.appearance.point_spacing_m);
  EXPECT_EQ(a.relocaliser.top_k, d.appearance.relocaliser.top_k);
  EXPECT_EQ(a.relocaliser.max_verified, d.appearance.relocaliser.max_verified);
  EXPECT_DOUBLE_EQ(a.relocaliser.accept_score, d.appearance.relocaliser.accept_score);
  EXPECT_DOUBLE_EQ(a.relocaliser.ambiguity_margin, d.appearance.relocaliser.ambiguity_margin);
  EXPECT_DOUBLE_EQ(a.relocaliser.corroboration_min_score, d.appearance.relocaliser.corroboration_min_score);
  EXPECT_EQ(a.relocaliser.min_query_features, d.appearance.relocaliser.min_query_features);
  EXPECT_EQ(a.relocaliser.whole_submap_candidates, d.appearance.relocaliser.whole_submap_candidates);
}

TEST(LocalisationConfig, ReadsOverridesAndAngleUnits) {
  LocalisationConfig config;
  const auto errors = ReadLocalisationOptions(
      YAML::Load(
          "lost_after_scans: 5\nmax_correction_deg: 45\n"
          "relocalisation: {candidates_per_scan: 6, branch_and_bound: {window_yaw_deg: 90, min_score: 0.6}}\n"
          "appearance: {window_scans: 12, accept_score: 0.55, top_k: 8, corroboration_min_score: 0}"),
      &config);
  ASSERT_THAT(errors, IsEmpty());
  EXPECT_EQ(config.localiser.lost_after_scans, 5);
  EXPECT_NEAR(config.localiser.max_correction_rad, 0.785398163, 1e-9);
  EXPECT_EQ(config.localiser.relocalisation_candidates_per_scan, 6u);
  EXPECT_NEAR(config.localiser.relocalisation.window_yaw_rad, 1.570796327, 1e-9);
  EXPECT_DOUBLE_EQ(config.localiser.relocalisation.min_score, 0.6);
  EXPECT_EQ(config.appearance.window_scans, 12u);
  EXPECT_DOUBLE_EQ(config.appearance.relocaliser.accept_score, 0.55);
  EXPECT_EQ(config.appearance.relocaliser.top_k, 8);
  EXPECT_DOUBLE_EQ(config.appearance.relocaliser.corroboration_min_score, 0.0);
  // Untouched keys keep their defaults.
  EXPECT_EQ(config.localiser.confirm_scans, LocaliserOptions().confirm_scans);
  EXPECT_EQ(config.appearance.min_window_scans, BowRelocalisationOptions().min_window_scans);
}

TEST(LocalisationConfig, RejectsUnknownKeysBadValuesAndInvalidOptions) {
  const auto read = [](const std::string& text) {
    LocalisationConfig config;
    return ReadLocalisationOptions(YAML::Load(text), &config);
  };
  EXPECT_THAT(read("lost_after: 3"), ElementsAre("localisation.lost_after: unknown key"));
  EXPECT_THAT(read("appearance: {window: 3}"), ElementsAre("localisation.appearance.window: unknown key"));
  EXPECT_THAT(read("min_score: high"), ElementsAre(HasSubstr("localisation.min_score")));
  EXPECT_THAT(read("relocalisation: {candidates_per_scan: 0}"),
              ElementsAre("localisation.relocalisation.candidates_per_scan: must be >= 1"));
  EXPECT_THAT(read("appearance: {window_scans: 2, min_window_scans: 3}"),
              ElementsAre("localisation.appearance: window_scans must be >= min_window_scans >= 1"));
  EXPECT_THAT(read("relocalisation: {branch_and_bound: {min_score: 2}}"),
              ElementsAre(HasSubstr("localisation: ")));
  EXPECT_THAT(read("appearance: {accept_score: 0}"),
              ElementsAre("localisation.appearance: relocaliser: accept_score must be in (0, 1]"));
  EXPECT_THAT(read("appearance: {corroboration_min_score: 1.5}"),
              ElementsAre("localisation.appearance: relocaliser: corroboration_min_score must be in [0, 1]"));
  EXPECT_THAT(read("appearance: {min_query_features: -1}"),
              ElementsAre("localisation.appearance: relocaliser: min_query_features must be >= 0"));
  EXPECT_THAT(read("appearance: {min_query_features: many}"),
              ElementsAre(HasSubstr("localisation.appearance.min_query_features")));
}

}  // namespace
}  // namespace wsdf
