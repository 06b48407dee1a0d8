#include "daemon/slam_config.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace wsdf {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr double kDegTolerance = 1e-5;  // radians: the file's degrees have three decimals

TEST(SlamConfig, ShippedConfigParsesAndEqualsTheBuiltInDefaults) {
  SlamSystemOptions options;
  options.default_scans_per_submap = 7;  // the file must set them back
  options.default_submap_min_path_length_m = 3.0;
  options.default_max_scans_per_submap = 9;
  options.default_submap_max_path_length_m = 5.0;
  options.default_min_scans_per_submap = 3;
  options.back_end.loop_closure.min_score = 0.9;
  options.back_end.odometry_sigma_rad_per_m = 1.0;
  options.back_end.loop_closure_loss = LoopClosureLoss::kCauchy;
  options.back_end.loop_closure_max_residual_sigmas = 3.0;
  options.back_end.tracked_loop_closure_path_m = 0.0;
  options.back_end.loop_closure_refinement_levels = 3;
  options.back_end.tracked_window_m = 4.0;
  options.back_end.tracked_window_yaw_rad = 1.0;
  LocalisationConfig localisation;  // its defaults: localisation_config_test
  const auto errors = LoadSlamOptionsFile(WSDF_SOURCE_DIR "/config/wsdf.yaml", {}, &options, &localisation);
  ASSERT_THAT(errors, IsEmpty());
  const SlamSystemOptions d;
  const SlamBackEndOptions& b = options.back_end;
  EXPECT_EQ(options.default_scans_per_submap, d.default_scans_per_submap);
  EXPECT_DOUBLE_EQ(options.default_submap_min_path_length_m, d.default_submap_min_path_length_m);
  EXPECT_EQ(options.default_max_scans_per_submap, d.default_max_scans_per_submap);
  EXPECT_DOUBLE_EQ(options.default_submap_max_path_length_m, d.default_submap_max_path_length_m);
  EXPECT_EQ(options.default_min_scans_per_submap, d.default_min_scans_per_submap);
  EXPECT_DOUBLE_EQ(b.intra_submap_sigma_m, d.back_end.intra_submap_sigma_m);
  EXPECT_NEAR(b.intra_submap_sigma_rad, d.back_end.intra_submap_sigma_rad, kDegTolerance);
  EXPECT_DOUBLE_EQ(b.intra_submap_max_anisotropy, d.back_end.intra_submap_max_anisotropy);
  EXPECT_DOUBLE_EQ(b.loop_closure_sigma_m, d.back_end.loop_closure_sigma_m);
  EXPECT_NEAR(b.loop_closure_sigma_rad, d.back_end.loop_closure_sigma_rad, kDegTolerance);
  EXPECT_DOUBLE_EQ(b.loop_closure_loss_scale, d.back_end.loop_closure_loss_scale);
  EXPECT_EQ(b.loop_closure_loss, d.back_end.loop_closure_loss);
  EXPECT_DOUBLE_EQ(b.loop_closure_max_residual_sigmas, d.back_end.loop_closure_max_residual_sigmas);
  EXPECT_DOUBLE_EQ(b.odometry_sigma_m, d.back_end.odometry_sigma_m);
  EXPECT_DOUBLE_EQ(b.odometry_sigma_per_m, d.back_end.odometry_sigma_per_m);
  EXPECT_NEAR(b.odometry_sigma_rad, d.back_end.odometry_sigma_rad, kDegTolerance);
  EXPECT_NEAR(b.odometry_sigma_rad_per_m, d.back_end.odometry_sigma_rad_per_m, kDegTolerance);
  EXPECT_EQ(b.optimize_every_n_nodes, d.back_end.optimize_every_n_nodes);
  EXPECT_EQ(b.max_optimizer_iterations, d.back_end.max_optimizer_iterations);
  EXPECT_DOUBLE_EQ(b.max_optimizer_time_s, d.back_end.max_optimizer_time_s);
  EXPECT_DOUBLE_EQ(b.loop_closure_search_distance_m, d.back_end.loop_closure_search_distance_m);
  EXPECT_EQ(b.loop_closure_every_n_nodes, d.back_end.loop_closure_every_n_nodes);
  EXPECT_EQ(b.max_candidates_per_node, d.back_end.max_candidates_per_node);
  EXPECT_EQ(b.min_loop_node_separation, d.back_end.min_loop_node_separation);
  EXPECT_DOUBLE_EQ(b.max_refinement_correction_m, d.back_end.max_refinement_correction_m);
  EXPECT_DOUBLE_EQ(b.tracked_loop_closure_path_m, d.back_end.tracked_loop_closure_path_m);
  EXPECT_EQ(b.loop_closure_refinement_levels, d.back_end.loop_closure_refinement_levels);
  EXPECT_DOUBLE_EQ(b.tracked_window_m, d.back_end.tracked_window_m);
  EXPECT_NEAR(b.tracked_window_yaw_rad, d.back_end.tracked_window_yaw_rad, kDegTolerance);
  EXPECT_DOUBLE_EQ(b.loop_closure.window_x_m, d.back_end.loop_closure.window_x_m);
  EXPECT_DOUBLE_EQ(b.loop_closure.window_y_m, d.back_end.loop_closure.window_y_m);
  EXPECT_NEAR(b.loop_closure.window_yaw_rad, d.back_end.loop_closure.window_yaw_rad, kDegTolerance);
  EXPECT_EQ(b.loop_closure.branch_and_bound_depth, d.back_end.loop_closure.branch_and_bound_depth);
  EXPECT_DOUBLE_EQ(b.loop_closure.min_score, d.back_end.loop_closure.min_score);
  EXPECT_DOUBLE_EQ(b.loop_closure.max_range_m, d.back_end.loop_closure.max_range_m);
  EXPECT_DOUBLE_EQ(b.loop_closure_voxel_filter.max_length_m,
                   d.back_end.loop_closure_voxel_filter.max_length_m);
  EXPECT_EQ(b.loop_closure_voxel_filter.min_num_points, d.back_end.loop_closure_voxel_filter.min_num_points);
  // The front_end section went to options.front_end.
  EXPECT_DOUBLE_EQ(options.front_end.odometry_prior_sigma_m, FrontEndOptions().odometry_prior_sigma_m);
}

TEST(SlamConfig, ReadsOverridesAndAngleUnits) {
  SlamSystemOptions options;
  const auto errors = ReadSlamOptions(
      YAML::Load("scans_per_submap: 60\npose_graph: {loop_closure_sigma_deg: 1.0, odometry_sigma_per_m: 0.2,"
                 " loop_closure_loss: cauchy}\n"
                 "loop_closure: {every_n_nodes: 1, tracked_path_m: 0, tracked_window_yaw_deg: 5, "
                 "branch_and_bound: {window_yaw_deg: 45, min_score: 0.6},"
                 " voxel_filter: {min_num_points: 50}}"),
      &options);
  ASSERT_THAT(errors, IsEmpty());
  EXPECT_EQ(options.default_scans_per_submap, 60);
  EXPECT_EQ(options.back_end.loop_closure_loss, LoopClosureLoss::kCauchy);
  EXPECT_NEAR(options.back_end.loop_closure_sigma_rad, 0.017453293, 1e-9);
  EXPECT_DOUBLE_EQ(options.back_end.odometry_sigma_per_m, 0.2);
  EXPECT_EQ(options.back_end.loop_closure_every_n_nodes, 1);
  EXPECT_DOUBLE_EQ(options.back_end.tracked_loop_closure_path_m, 0.0);
  EXPECT_NEAR(options.back_end.tracked_window_yaw_rad, 0.087266463, 1e-9);
  EXPECT_NEAR(options.back_end.loop_closure.window_yaw_rad, 0.785398163, 1e-9);
  EXPECT_DOUBLE_EQ(options.back_end.loop_closure.min_score, 0.6);
  EXPECT_EQ(options.back_end.loop_closure_voxel_filter.min_num_points, 50u);
  // Untouched keys keep their defaults.
  EXPECT_DOUBLE_EQ(options.back_end.intra_submap_sigma_m, SlamBackEndOptions().intra_submap_sigma_m);
}

TEST(SlamConfig, RejectsUnknownKeysBadValuesAndInvalidOptions) {
  // Each case reads over fresh defaults (a failed read may leave some values set; its caller stops).
  const auto read = [](const std::string& text) {
    SlamSystemOptions options;
    return ReadSlamOptions(YAML::Load(text), &options);
  };
  EXPECT_THAT(read("pose_graph: {intra_submap_sigma: 0.1}"),
              ElementsAre("slam.pose_graph.intra_submap_sigma: unknown key"));
  EXPECT_THAT(read("loop_closure: {every_n_nodes: often}"),
              ElementsAre(HasSubstr("slam.loop_closure.every_n_nodes")));
  EXPECT_THAT(read("pose_graph: {loop_closure_loss: l2}"),
              ElementsAre("slam.pose_graph.loop_closure_loss: expected huber or cauchy"));
  EXPECT_THAT(read("pose_graph: {loop_closure_max_residual_sigmas: -1}"),
              ElementsAre("slam: loop_closure_max_residual_sigmas must be >= 0"));
  EXPECT_THAT(read("scans_per_submap: 1"), ElementsAre("slam.scans_per_submap: must be >= 2"));
  EXPECT_THAT(read("submap_min_path_length_m: -5"),
              ElementsAre("slam.submap_min_path_length_m: must be >= 0"));
  EXPECT_THAT(read("{submap_min_path_length_m: 40, scans_per_submap: 50, max_scans_per_submap: 49}"),
              ElementsAre("slam.max_scans_per_submap: must be >= scans_per_submap"));
  EXPECT_THAT(read("submap_max_path_length_m: -1"),
              ElementsAre("slam.submap_max_path_length_m: must be >= 0"));
  EXPECT_THAT(read("submap_min_path_length_m: 50"),
              ElementsAre("slam.submap_max_path_length_m: must be >= submap_min_path_length_m"));
  EXPECT_THAT(read("{submap_min_path_length_m: 50, submap_max_path_length_m: 0}"), IsEmpty());
  EXPECT_THAT(read("min_scans_per_submap: 1"), ElementsAre("slam.min_scans_per_submap: must be >= 2"));
  EXPECT_THAT(read("submap_max_path_length_m: far"), ElementsAre(HasSubstr("slam.submap_max_path_length_m")));
  EXPECT_THAT(read("min_scans_per_submap: many"), ElementsAre(HasSubstr("slam.min_scans_per_submap")));
  EXPECT_THAT(read("submap_min_path_length_m: far"), ElementsAre(HasSubstr("slam.submap_min_path_length_m")));
  EXPECT_THAT(read("loop_closure: {voxel_filter: {min_num_points: -3}}"),
              ElementsAre("slam.loop_closure.voxel_filter.min_num_points: must be >= 0"));
  EXPECT_THAT(read("loop_closure: {refinement_levels: 0}"),
              ElementsAre("slam: loop_closure_refinement_levels must be >= 1"));
  EXPECT_THAT(
      read("loop_closure: {tracked_window_m: -1}"),
      ElementsAre("slam: tracked_loop_closure_path_m, tracked_window_m and tracked_window_yaw_rad must be "
                  ">= 0"));
  EXPECT_THAT(read("pose_graph: {odometry_sigma_m: 0}"), ElementsAre("slam: constraint sigmas must be > 0"));
  EXPECT_THAT(read("pose_graph: {intra_submap_max_anisotropy: 0.5}"),
              ElementsAre("slam: intra_submap_max_anisotropy must be >= 1"));
  EXPECT_THAT(read("pose_graph: {intra_submap_max_anisotropy: wide}"),
              ElementsAre(HasSubstr("slam.pose_graph.intra_submap_max_anisotropy")));
  EXPECT_THAT(read("loop_closure: {branch_and_bound: {min_score: 2}}"),
              ElementsAre("slam: branch_and_bound min_score must be in [0, 1]"));
}

TEST(SlamConfig, FileErrorsNameTheFileAndUnknownSections) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "wsdf_slam_config_test.yaml";
  {
    std::ofstream out(path);
    out << "slam: {loop_closure: {min_score: 0.5}}\nbackend: {}\n";
  }
  SlamSystemOptions options;
  const auto errors = LoadSlamOptionsFile(path.string(), {}, &options);
  EXPECT_THAT(errors, ElementsAre(path.string() + ": backend: unknown section"));
  {
    std::ofstream out(path);
    out << "slam: {loop_closure: {min_score: 0.5}}\n";
  }
  EXPECT_THAT(LoadSlamOptionsFile(path.string(), {}, &options),
              ElementsAre(path.string() + ": slam.loop_closure.min_score: unknown key"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wsdf
