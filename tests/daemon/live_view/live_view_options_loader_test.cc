#include "daemon/live_view/live_view_options_loader.h"

#include <gtest/gtest.h>

namespace wsdf::daemon {
namespace {

std::vector<std::string> Load(const std::string& text, LiveViewOptions* options) {
  return LoadLiveViewOptions(YAML::Load(text), "live_view", options);
}

TEST(LoadLiveViewOptions, AbsentSectionKeepsTheDefaultsOffOnLoopback) {
  LiveViewOptions options;
  EXPECT_TRUE(LoadLiveViewOptions(YAML::Node(), "live_view", &options).empty());
  EXPECT_FALSE(options.enabled);
  EXPECT_EQ(options.bind_address, "127.0.0.1");
  EXPECT_EQ(options.port, 8765);
}

TEST(LoadLiveViewOptions, ReadsEveryKey) {
  LiveViewOptions options;
  const auto errors = Load(
      "{enabled: true, bind_address: '::1', port: 0, max_clients: 3, max_client_queue_bytes: 100000,"
      " map_period_s: 2.5, map_resolution_m: 0.2, map_max_cells: 500, max_trajectory_poses: 10,"
      " status_period_s: 0.5}",
      &options);
  ASSERT_TRUE(errors.empty()) << errors.front();
  EXPECT_TRUE(options.enabled);
  EXPECT_EQ(options.bind_address, "::1");
  EXPECT_EQ(options.port, 0);
  EXPECT_EQ(options.max_clients, 3);
  EXPECT_EQ(options.max_client_queue_bytes, 100000);
  EXPECT_DOUBLE_EQ(options.map_period_s, 2.5);
  EXPECT_DOUBLE_EQ(options.map_resolution_m, 0.2);
  EXPECT_EQ(options.map_max_cells, 500);
  EXPECT_EQ(options.max_trajectory_poses, 10);
  EXPECT_DOUBLE_EQ(options.status_period_s, 0.5);
}

TEST(LoadLiveViewOptions, UnknownKeysWrongTypesAndBadValuesAreErrorsWithTheirPath) {
  LiveViewOptions options;
  auto errors = Load("{enabeld: true}", &options);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("live_view.enabeld"), std::string::npos) << errors[0];
  errors = Load("{port: eighty}", &options);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("live_view.port"), std::string::npos) << errors[0];
  options = LiveViewOptions();
  errors = Load("{port: 70000}", &options);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("live_view.port: expected 0..65535"), std::string::npos) << errors[0];
  options = LiveViewOptions();
  errors = Load("{enabled: true, bind_address: 'localhost'}", &options);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("live_view.bind_address"), std::string::npos) << errors[0];
  options = LiveViewOptions();
  errors = Load("{map_period_s: 0}", &options);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("map_period_s"), std::string::npos) << errors[0];
}

}  // namespace
}  // namespace wsdf::daemon
