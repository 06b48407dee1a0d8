#include "daemon/server/pose_server_options_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace wsdf::daemon {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

TEST(PoseServerOptions, DefaultsAreValidAndLoopback) {
  const PoseServerOptions options;
  EXPECT_EQ(options.Validate(), "");
  EXPECT_EQ(options.tcp_bind_address, "127.0.0.1");
  EXPECT_EQ(options.unix_socket_path, "/run/wsdf-slamd/pose.sock");
}

TEST(PoseServerOptions, AbsentSectionKeepsDefaults) {
  PoseServerOptions options;
  EXPECT_THAT(LoadPoseServerOptions(YAML::Node(), "pose_server", &options), IsEmpty());
  EXPECT_EQ(options.tcp_port, PoseServerOptions().tcp_port);
}

TEST(PoseServerOptions, ReadsEveryKey) {
  const YAML::Node node = YAML::Load(R"(
unix_socket_path: /tmp/x.sock
unix_socket_mode: "0600"
tcp_enabled: false
tcp_bind_address: "::1"
tcp_port: 0
max_clients: 3
max_request_line_bytes: 128
max_client_buffer_bytes: 8192
max_subscribe_rate_hz: 20.5
)");
  PoseServerOptions options;
  EXPECT_THAT(LoadPoseServerOptions(node, "pose_server", &options), IsEmpty());
  EXPECT_EQ(options.unix_socket_path, "/tmp/x.sock");
  EXPECT_EQ(options.unix_socket_mode, 0600u);
  EXPECT_FALSE(options.tcp_enabled);
  EXPECT_EQ(options.tcp_bind_address, "::1");
  EXPECT_EQ(options.tcp_port, 0);
  EXPECT_EQ(options.max_clients, 3);
  EXPECT_EQ(options.max_request_line_bytes, 128);
  EXPECT_EQ(options.max_client_buffer_bytes, 8192);
  EXPECT_DOUBLE_EQ(options.max_subscribe_rate_hz, 20.5);
}

TEST(PoseServerOptions, AnUnquotedOctalModeReadsTheSame) {
  PoseServerOptions options;
  EXPECT_THAT(LoadPoseServerOptions(YAML::Load("unix_socket_mode: 0640"), "pose_server", &options),
              IsEmpty());
  EXPECT_EQ(options.unix_socket_mode, 0640u);
}

TEST(PoseServerOptions, UnknownKeyIsAnErrorNamingItsPath) {
  PoseServerOptions options;
  EXPECT_THAT(LoadPoseServerOptions(YAML::Load("tcp_prot: 1"), "pose_server", &options),
              ElementsAre(HasSubstr("pose_server.tcp_prot")));
}

TEST(PoseServerOptions, OutOfRangeValuesAreErrorsNamingTheKeyPath) {
  const std::pair<const char*, const char*> cases[] = {
      {"tcp_port: 70000", "daemon.pose_server.tcp_port"},
      {"max_clients: 0", "daemon.pose_server.max_clients"},
      {"max_request_line_bytes: 10", "daemon.pose_server.max_request_line_bytes"},
      {"max_client_buffer_bytes: 100", "daemon.pose_server.max_client_buffer_bytes"},
      {"max_subscribe_rate_hz: 0", "daemon.pose_server.max_subscribe_rate_hz"},
      {"tcp_bind_address: localhost", "daemon.pose_server.tcp_bind_address"},
      {"unix_socket_mode: \"0999\"", "daemon.pose_server.unix_socket_mode"},
      {"unix_socket_mode: \"0066\"", "daemon.pose_server.unix_socket_mode"},
      {"{unix_socket_path: \"\", tcp_enabled: false}", "daemon.pose_server.unix_socket_path"},
      {"tcp_port: [1]", "daemon.pose_server.tcp_port"},
  };
  for (const auto& [yaml, path] : cases) {
    PoseServerOptions options;
    EXPECT_THAT(LoadPoseServerOptions(YAML::Load(yaml), "daemon.pose_server", &options),
                ElementsAre(HasSubstr(path)))
        << yaml;
  }
}

TEST(PoseServerOptions, ANonMappingSectionIsAnError) {
  PoseServerOptions options;
  EXPECT_THAT(LoadPoseServerOptions(YAML::Load("[1, 2]"), "pose_server", &options),
              ElementsAre(HasSubstr("pose_server: expected a mapping")));
}

}  // namespace
}  // namespace wsdf::daemon
