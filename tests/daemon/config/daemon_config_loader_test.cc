#include "daemon/config/daemon_config_loader.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

const std::filesystem::path kConfigDir = WSDF_CONFIG_DIR;

std::string Joined(const std::vector<std::string>& errors) {
  std::string all;
  for (const std::string& e : errors) all += e + "\n";
  return all;
}

TEST(DaemonConfigLoaderTest, EveryShippedDaemonConfigParsesWithEveryShippedCanFile) {
  std::vector<std::string> errors;
  const std::optional<DaemonConfig> config = LoadDaemonConfig(kConfigDir / "wsdf-slamd.yaml", &errors);
  ASSERT_TRUE(config) << Joined(errors);
  EXPECT_EQ(config->lidar.msop_port, 6699);
  EXPECT_EQ(config->pose_server.tcp_bind_address, "127.0.0.1");
  EXPECT_EQ(config->can.can.socket.interface, "can0");
  EXPECT_EQ(config->state.directory, "/var/lib/wsdf-slam");
  for (const auto& entry : std::filesystem::directory_iterator(kConfigDir / "can")) {
    if (entry.path().extension() != ".yaml") continue;
    errors.clear();
    const std::string yaml = "can: {config_file: " + entry.path().string() + ", interface: vcan0}\n";
    const std::optional<DaemonConfig> with_can = ParseDaemonConfig(yaml, kConfigDir, &errors);
    ASSERT_TRUE(with_can) << entry.path() << ": " << Joined(errors);
    EXPECT_EQ(with_can->can.can.socket.interface, "vcan0");
  }
}

TEST(DaemonConfigLoaderTest, TheShippedFileStatesTheBuiltInDefaults) {
  std::vector<std::string> errors;
  const std::optional<DaemonConfig> shipped = LoadDaemonConfig(kConfigDir / "wsdf-slamd.yaml", &errors);
  ASSERT_TRUE(shipped) << Joined(errors);
  const DaemonConfig defaults;
  EXPECT_EQ(shipped->runtime.sensor_queue_capacity, defaults.runtime.sensor_queue_capacity);
  EXPECT_EQ(shipped->runtime.back_end_queue_capacity, defaults.runtime.back_end_queue_capacity);
  EXPECT_EQ(shipped->runtime.back_end_threads, defaults.runtime.back_end_threads);
  EXPECT_EQ(shipped->runtime.front_end_priority, defaults.runtime.front_end_priority);
  EXPECT_EQ(shipped->runtime.status_interval_s, defaults.runtime.status_interval_s);
  EXPECT_EQ(shipped->runtime.lidar_silent_timeout_s, defaults.runtime.lidar_silent_timeout_s);
  EXPECT_EQ(shipped->can.silent_timeout_s, defaults.can.silent_timeout_s);
  EXPECT_EQ(shipped->udp.receive_buffer_bytes, defaults.udp.receive_buffer_bytes);
  EXPECT_EQ(shipped->projection.projection.beams, defaults.projection.projection.beams);
  EXPECT_EQ(shipped->projection.projection.z_min_m, defaults.projection.projection.z_min_m);
  EXPECT_EQ(shipped->projection.max_extrapolation_s, defaults.projection.max_extrapolation_s);
  EXPECT_EQ(shipped->projection.odometry_slack_s, defaults.projection.odometry_slack_s);
  EXPECT_EQ(shipped->pose_server.tcp_port, defaults.pose_server.tcp_port);
  EXPECT_EQ(shipped->pose_server.max_clients, defaults.pose_server.max_clients);
  EXPECT_EQ(shipped->state.final_map_name, defaults.state.final_map_name);
  EXPECT_EQ(shipped->state.save_state, defaults.state.save_state);
  EXPECT_EQ(shipped->state.load_state, defaults.state.load_state);
  EXPECT_EQ(shipped->live_view.enabled, defaults.live_view.enabled);
  EXPECT_EQ(shipped->live_view.bind_address, defaults.live_view.bind_address);
  EXPECT_EQ(shipped->live_view.port, defaults.live_view.port);
  EXPECT_EQ(shipped->live_view.max_client_queue_bytes, defaults.live_view.max_client_queue_bytes);
  EXPECT_EQ(shipped->live_view.map_period_s, defaults.live_view.map_period_s);
  EXPECT_EQ(shipped->live_view.map_max_cells, defaults.live_view.map_max_cells);
  // The one deliberate difference: the shipped file relocalises by appearance with the shipped vocabulary
  // (relative to the config file), the built-in default (no file to point at) by branch and bound.
  EXPECT_TRUE(defaults.state.relocalisation_vocabulary.empty());
  EXPECT_EQ(shipped->state.relocalisation_vocabulary, kConfigDir / "vocabulary/wsdf-orb-k10d3.voc");
  EXPECT_TRUE(std::filesystem::is_regular_file(shipped->state.relocalisation_vocabulary));
}

TEST(DaemonConfigLoaderTest, TheRelocalisationVocabularyIsRelativeToTheConfigFile) {
  std::vector<std::string> errors;
  const std::optional<DaemonConfig> relative = ParseDaemonConfig(
      "can: {enabled: false}\nstate: {relocalisation_vocabulary: v/x.voc}\n", "/etc/wsdf-slam", &errors);
  ASSERT_TRUE(relative) << Joined(errors);
  EXPECT_EQ(relative->state.relocalisation_vocabulary, std::filesystem::path("/etc/wsdf-slam/v/x.voc"));
  const std::optional<DaemonConfig> absolute = ParseDaemonConfig(
      "can: {enabled: false}\nstate: {relocalisation_vocabulary: /opt/x.voc}\n", "/etc/wsdf-slam", &errors);
  ASSERT_TRUE(absolute) << Joined(errors);
  EXPECT_EQ(absolute->state.relocalisation_vocabulary, std::filesystem::path("/opt/x.voc"));
  const std::optional<DaemonConfig> loop = ParseDaemonConfig(
      "can: {enabled: false}\nstate: {loop_closure_vocabulary: v/y.voc}\n", "/etc/wsdf-slam", &errors);
  ASSERT_TRUE(loop) << Joined(errors);
  EXPECT_EQ(loop->state.loop_closure_vocabulary, std::filesystem::path("/etc/wsdf-slam/v/y.voc"));
  EXPECT_TRUE(DaemonConfig{}.state.loop_closure_vocabulary.empty());  // off unless configured
}

TEST(DaemonConfigLoaderTest, TheLiveViewSectionIsReadStrictly) {
  std::vector<std::string> errors;
  const std::optional<DaemonConfig> config =
      ParseDaemonConfig("can: {enabled: false}\nlive_view: {enabled: true, port: 0}\n", kConfigDir, &errors);
  ASSERT_TRUE(config) << Joined(errors);
  EXPECT_TRUE(config->live_view.enabled);
  EXPECT_EQ(config->live_view.port, 0);
  EXPECT_FALSE(ParseDaemonConfig("can: {enabled: false}\nlive_view: {prot: 1}\n", kConfigDir, &errors));
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.back().find("live_view.prot"), std::string::npos) << Joined(errors);
}

TEST(DaemonConfigLoaderTest, TheEffectiveConfigIsDescribed) {
  std::vector<std::string> errors;
  const std::optional<DaemonConfig> config =
      ParseDaemonConfig("can: {enabled: false}\n", kConfigDir, &errors);
  ASSERT_TRUE(config) << Joined(errors);
  const std::string text = DescribeDaemonConfig(*config);
  EXPECT_NE(text.find("msop_port: 6699"), std::string::npos) << text;
  EXPECT_NE(text.find("front_end_priority: 50"), std::string::npos) << text;
}

TEST(DaemonConfigLoaderTest, UnknownKeysAreErrorsNamingTheirPath) {
  std::vector<std::string> errors;
  EXPECT_FALSE(
      ParseDaemonConfig("can: {enabled: false}\nlidar: {msop_prot: 1}\nextra: 1\n", kConfigDir, &errors));
  const std::string all = Joined(errors);
  EXPECT_NE(all.find("lidar.msop_prot: unknown key"), std::string::npos) << all;
  EXPECT_NE(all.find("extra: unknown key"), std::string::npos) << all;
  errors.clear();
  EXPECT_FALSE(
      ParseDaemonConfig("can: {enabled: false}\nprojection: {mount: {z: 1}}\n", kConfigDir, &errors));
  EXPECT_NE(Joined(errors).find("projection.mount.z: unknown key"), std::string::npos) << Joined(errors);
  errors.clear();
  EXPECT_FALSE(
      ParseDaemonConfig("can: {enabled: false}\nfront_end: {wsdf_lm: {levles: 2}}\n", kConfigDir, &errors));
  EXPECT_NE(Joined(errors).find("front_end.wsdf_lm.levles"), std::string::npos) << Joined(errors);
  errors.clear();
  EXPECT_FALSE(ParseDaemonConfig("can: {enabled: false}\npose_server: {tcp_prt: 1}\n", kConfigDir, &errors));
  EXPECT_NE(Joined(errors).find("pose_server.tcp_prt"), std::string::npos) << Joined(errors);
}

TEST(DaemonConfigLoaderTest, OutOfRangeAndWrongTypesAreErrorsNamingTheirPath) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"lidar: {msop_port: 70000}", "lidar.msop_port"},
      {"lidar: {model: rs32}", "lidar.model"},
      {"runtime: {front_end_priority: 100}", "runtime.front_end_priority"},
      {"runtime: {sensor_queue_capacity: 1}", "runtime.sensor_queue_capacity"},
      {"runtime: {back_end_threads: 0}", "runtime.back_end_threads"},
      {"runtime: {lock_memory: maybe}", "runtime.lock_memory"},
      {"projection: {rings: [7, 80]}", "projection.rings"},
      {"projection: {mode: sideways}", "projection.mode"},
      {"projection: {z_min_m: 3.0, z_max_m: 1.0}", "projection:"},
      {"projection: {odometry_slack_s: 0.2}", "odometry_slack_s"},
      {"state: {final_map_name: ../etc}", "state.final_map_name"},
      {"state: {load_state: /var/lib/x.wsdfstate}", "state.load_state"},
      {"state: {load_state: last.wsdfstate}", "state.load_state"},
      {"state: {save_state: sometimes}", "state.save_state"},
      {"can: {silent_timeout_s: -1}", "can.silent_timeout_s"},
      {"can: {config_file: missing.yaml}", "can.config_file"},
      {"can: {stamp_clock: gps}", "can.stamp_clock"},
      {"can: {stamp_clock: lidar}", "can.stamp_clock: lidar needs lidar.time_source: packet"},
      {"can: {clock_fit: {window_s: 0.1}}", "can.clock_fit.window_s"},
      {"can: {clock_fit: {windw_s: 1}}", "can.clock_fit.windw_s"},
      {"front_end: {sensor_pose: {x_m: 0.3}}", "front_end.sensor_pose"},
      {"pose_server: {max_clients: -3}", "pose_server.max_clients"},
  };
  for (const auto& [yaml, path] : cases) {
    std::vector<std::string> errors;
    const std::string text = (yaml.starts_with("can:") ? "" : "can: {enabled: false}\n") + yaml + "\n";
    EXPECT_FALSE(ParseDaemonConfig(text, kConfigDir, &errors)) << yaml;
    EXPECT_NE(Joined(errors).find(path), std::string::npos) << yaml << " gave: " << Joined(errors);
  }
}

TEST(DaemonConfigLoaderTest, CanFramesCanBeStampedInTheLidarClock) {
  std::vector<std::string> errors;
  const std::optional<DaemonConfig> config = ParseDaemonConfig(
      "lidar: {time_source: packet}\ncan: {stamp_clock: lidar, clock_fit: {window_s: 20.0}}\n", kConfigDir,
      &errors);
  ASSERT_TRUE(config) << Joined(errors);
  EXPECT_EQ(config->can.stamp_clock, CanInputConfig::StampClock::kLidar);
  EXPECT_EQ(config->can.clock_fit.window_s, 20.0);
  EXPECT_NE(DescribeDaemonConfig(*config).find("stamp_clock: lidar"), std::string::npos);
}

TEST(DaemonConfigLoaderTest, BrokenYamlIsAnErrorNotAThrow) {
  std::vector<std::string> errors;
  EXPECT_FALSE(ParseDaemonConfig("lidar: [unclosed", kConfigDir, &errors));
  ASSERT_FALSE(errors.empty());
  errors.clear();
  EXPECT_FALSE(ParseDaemonConfig("- a\n- b\n", kConfigDir, &errors));
  EXPECT_FALSE(errors.empty());
}

}  // namespace
}  // namespace wsdf
