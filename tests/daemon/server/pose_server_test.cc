#include "daemon/server/pose_server.h"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/daemon/server/line_client.h"
#include "tests/daemon/server/pose_server_harness.h"

namespace wsdf::daemon {
namespace {

using nlohmann::json;
using Values = PoseServerCounters::Values;

std::string ClassOf(const json& object) {
  return object.is_object() ? object.value("class", "") : "<not json>";
}

std::uint64_t SeqOf(const json& object) {
  return object.is_object() ? object.value("seq", std::uint64_t{0}) : 0;
}

/// Connects over the Unix socket and reads the banner.
std::unique_ptr<LineClient> Connect(PoseServerHarness& harness, int receive_buffer_bytes = 0) {
  auto client = std::make_unique<LineClient>();
  EXPECT_TRUE(client->ConnectUnix(harness.socket_path(), receive_buffer_bytes));
  EXPECT_EQ(ClassOf(client->ReadJson()), "VERSION");
  return client;
}

TEST(PoseServer, SendsAVersionBannerOnUnixAndTcp) {
  PoseServerHarness harness;
  ASSERT_EQ(harness.start_error(), "");
  LineClient unix_client;
  ASSERT_TRUE(unix_client.ConnectUnix(harness.socket_path()));
  const json banner = unix_client.ReadJson();
  EXPECT_EQ(ClassOf(banner), "VERSION");
  EXPECT_EQ(banner["proto_major"], 1);
  EXPECT_EQ(banner["proto_minor"], 0);
  EXPECT_EQ(banner["release"], WSDF_PROJECT_VERSION);
  EXPECT_EQ(unix_client.ReadLine(std::chrono::milliseconds(1)), std::nullopt);  // One banner only.
  ASSERT_NE(harness.tcp_port(), 0);
  LineClient tcp_client;
  ASSERT_TRUE(tcp_client.ConnectTcp(harness.tcp_port()));
  EXPECT_EQ(ClassOf(tcp_client.ReadJson()), "VERSION");
  EXPECT_EQ(ClassOf(tcp_client.Request({{"request", "version"}})), "VERSION");
}

TEST(PoseServer, SocketFileHasTheConfiguredMode) {
  PoseServerOptions options = PoseServerHarness::TestOptions();
  options.unix_socket_mode = 0600;
  PoseServerHarness harness(options);
  ASSERT_EQ(harness.start_error(), "");
  struct stat info {};
  ASSERT_EQ(::stat(harness.socket_path().c_str(), &info), 0);
  EXPECT_TRUE(S_ISSOCK(info.st_mode));
  EXPECT_EQ(info.st_mode & 0777, 0600u);
}

TEST(PoseServer, GetPoseBeforeAndAfterTheFirstPose) {
  PoseServerHarness harness;
  auto client = Connect(harness);
  const json none = client->Request({{"request", "get_pose"}, {"id", 7}});
  EXPECT_EQ(ClassOf(none), "ERROR");
  EXPECT_EQ(none["code"], "no_pose");
  EXPECT_EQ(none["id"], 7);
  harness.service().SetLatestPose(SyntheticPose(42));
  const json pose = client->Request({{"request", "get_pose"}, {"id", "abc"}}, /*skip_poses=*/false);
  ASSERT_EQ(ClassOf(pose), "POSE") << pose;
  EXPECT_EQ(pose["id"], "abc");
  EXPECT_EQ(pose["seq"], 42);
  EXPECT_EQ(pose["sensor_stamp_ns"], SyntheticPose(42).sensor_stamp_ns);
  EXPECT_NEAR(pose["sensor_stamp_s"].get<double>(), 1.7e9 + 4.2, 1e-6);
  EXPECT_EQ(pose["host_stamp_ns"], SyntheticPose(42).host_stamp_ns);
  EXPECT_EQ(pose["frame_id"], "map");
  EXPECT_EQ(pose["odom_frame_id"], "odom");
  EXPECT_EQ(pose["child_frame_id"], "base_link");
  EXPECT_DOUBLE_EQ(pose["x"].get<double>(), 4.2);
  EXPECT_DOUBLE_EQ(pose["y"].get<double>(), -2.1);
  EXPECT_DOUBLE_EQ(pose["yaw"].get<double>(), 0.42);
  EXPECT_DOUBLE_EQ(pose["T_map_odom"]["x"].get<double>(), 0.5);
  ASSERT_EQ(pose["covariance"].size(), 9u);
  EXPECT_DOUBLE_EQ(pose["covariance"][4].get<double>(), 0.0009);
  EXPECT_EQ(pose["state"], "tracking");
  EXPECT_DOUBLE_EQ(pose["match_score"].get<double>(), 0.875);
}

TEST(PoseServer, LinesStartWithClassThenId) {
  PoseServerHarness harness;
  harness.service().SetLatestPose(SyntheticPose(2));
  auto client = Connect(harness);
  ASSERT_TRUE(client->SendLine(R"({"request":"get_pose","id":"q"})"));
  const std::optional<std::string> line = client->ReadLine();
  ASSERT_TRUE(line);
  EXPECT_EQ(line->rfind(R"({"class":"POSE","id":"q",)", 0), 0u) << *line;
}

TEST(PoseServer, NonFinitePoseFieldsAreLeftOutNeverNull) {
  PoseServerHarness harness;
  PoseMessage pose = SyntheticPose(1);
  pose.covariance[0] = std::numeric_limits<double>::infinity();
  pose.match_score = std::numeric_limits<double>::quiet_NaN();
  harness.service().SetLatestPose(pose);
  auto client = Connect(harness);
  const json reply = client->Request({{"request", "get_pose"}}, /*skip_poses=*/false);
  EXPECT_FALSE(reply.contains("covariance"));
  EXPECT_FALSE(reply.contains("match_score"));
  EXPECT_TRUE(reply.contains("x"));
}

TEST(PoseServer, SubscribeAtRateZeroDeliversEveryPoseInOrder) {
  PoseServerHarness harness;
  auto client = Connect(harness);
  const json reply = client->Request({{"request", "subscribe"}, {"id", 1}});
  EXPECT_EQ(ClassOf(reply), "SUBSCRIBED");
  EXPECT_EQ(reply["rate_hz"], 0.0);
  EXPECT_EQ(reply["id"], 1);
  for (std::uint64_t seq = 1; seq <= 50; ++seq) harness.server().PublishPose(SyntheticPose(seq));
  for (std::uint64_t seq = 1; seq <= 50; ++seq) {
    const json pose = client->ReadJson();
    ASSERT_EQ(ClassOf(pose), "POSE");
    EXPECT_EQ(pose["seq"], seq);
    EXPECT_FALSE(pose.contains("id"));
  }
}

TEST(PoseServer, RateLimitedSubscriptionSendsTheLatestPose) {
  PoseServerHarness harness;
  auto client = Connect(harness);
  EXPECT_EQ(client->Request({{"request", "subscribe"}, {"rate_hz", 5}})["rate_hz"], 5.0);
  for (std::uint64_t seq = 1; seq <= 50; ++seq) harness.server().PublishPose(SyntheticPose(seq));
  std::vector<std::uint64_t> received;
  while (received.empty() || received.back() != 50) {
    const json pose = client->ReadJson(std::chrono::seconds(5));
    ASSERT_EQ(ClassOf(pose), "POSE") << "received " << received.size();
    received.push_back(pose["seq"].get<std::uint64_t>());
  }
  EXPECT_EQ(received.front(), 1u);
  EXPECT_LT(received.size(), 50u);
  EXPECT_GT(harness.server().Counters().poses_superseded, 0u);
}

TEST(PoseServer, SubscribeRateIsClampedAndValidated) {
  PoseServerOptions options = PoseServerHarness::TestOptions();
  options.max_subscribe_rate_hz = 20;
  PoseServerHarness harness(options);
  auto client = Connect(harness);
  EXPECT_EQ(client->Request({{"request", "subscribe"}, {"rate_hz", 1000}})["rate_hz"], 20.0);
  const json negative = client->Request({{"request", "subscribe"}, {"rate_hz", -1}});
  EXPECT_EQ(negative["code"], "invalid_argument");
  const json text = client->Request({{"request", "subscribe"}, {"rate_hz", "fast"}});
  EXPECT_EQ(text["code"], "invalid_argument");
}

TEST(PoseServer, UnsubscribeStopsThePoses) {
  PoseServerHarness harness;
  auto client = Connect(harness);
  client->Request({{"request", "subscribe"}});
  EXPECT_EQ(ClassOf(client->Request({{"request", "unsubscribe"}})), "UNSUBSCRIBED");
  harness.server().PublishPose(SyntheticPose(1));
  // The pose was posted before the request is read, so a POSE would come first.
  EXPECT_EQ(ClassOf(client->Request({{"request", "status"}}, /*skip_poses=*/false)), "STATUS");
}

TEST(PoseServer, StatusMergesTheServiceAndTheServerCounters) {
  PoseServerHarness harness;
  auto client = Connect(harness);
  const json status = client->Request({{"request", "status"}, {"id", 3}});
  EXPECT_EQ(ClassOf(status), "STATUS");
  EXPECT_EQ(status["id"], 3);
  EXPECT_EQ(status["uptime_s"], 12.5);
  EXPECT_EQ(status["pose_server"]["clients_connected"], 1);
  EXPECT_EQ(status["pose_server"]["requests"], 1);
}

TEST(PoseServer, SaveMapPassesAValidNameAndRejectsPaths) {
  PoseServerHarness harness;
  auto client = Connect(harness);
  const json saved = client->Request({{"request", "save_map"}, {"name", "lab_2-floor"}, {"id", 9}});
  ASSERT_EQ(ClassOf(saved), "SAVE_MAP") << saved;
  EXPECT_EQ(saved["name"], "lab_2-floor");
  EXPECT_EQ(saved["id"], 9);
  EXPECT_EQ(saved["files"].size(), 2u);
  const json bad_names[] = {"../x", "/etc/passwd", "", std::string(65, 'a'), "a b", "x.yaml", 5, nullptr};
  for (const json& name : bad_names) {
    const json reply = client->Request({{"request", "save_map"}, {"name", name}});
    EXPECT_EQ(reply["code"], "invalid_argument") << name;
    EXPECT_EQ(reply["request"], "save_map");
  }
  EXPECT_EQ(client->Request({{"request", "save_map"}})["code"], "invalid_argument");
  EXPECT_EQ(ClassOf(client->Request({{"request", "save_map"}, {"name", std::string(64, 'a')}})), "SAVE_MAP");
  EXPECT_THAT(harness.service().saved_map_names(),
              ::testing::ElementsAre("lab_2-floor", std::string(64, 'a')));
}

TEST(PoseServer, ARefusedServiceCallIsAnErrorObject) {
  PoseServerHarness harness;
  auto client = Connect(harness);
  const json reply = client->Request({{"request", "save_map"}, {"name", "fail_disk"}, {"id", 4}});
  EXPECT_EQ(ClassOf(reply), "ERROR");
  EXPECT_EQ(reply["code"], "service_error");
  EXPECT_EQ(reply["request"], "save_map");
  EXPECT_EQ(reply["id"], 4);
  EXPECT_THAT(reply["message"].get<std::string>(), ::testing::HasSubstr("disk full"));
}

TEST(PoseServer, RelocaliseAndSetPose) {
  PoseServerHarness harness;
  auto client = Connect(harness);
  const json relocalise = client->Request({{"request", "relocalise"}});
  EXPECT_EQ(ClassOf(relocalise), "RELOCALISE");
  EXPECT_EQ(relocalise["accepted"], true);
  EXPECT_EQ(harness.service().relocalise_calls(), 1);
  const json set = client->Request({{"request", "set_pose"}, {"x", 1.5}, {"y", -2}, {"yaw", 0.25}});
  EXPECT_EQ(ClassOf(set), "SET_POSE");
  EXPECT_EQ(set["x"], 1.5);
  ASSERT_EQ(harness.service().set_poses().size(), 1u);
  EXPECT_EQ(harness.service().set_poses()[0], (std::array<double, 3>{1.5, -2, 0.25}));
  EXPECT_EQ(client->Request({{"request", "set_pose"}, {"x", 1}, {"y", 2}})["code"], "invalid_argument");
  EXPECT_EQ(client->Request({{"request", "set_pose"}, {"x", "1"}, {"y", 2}, {"yaw", 0}})["code"],
            "invalid_argument");
  EXPECT_EQ(harness.service().set_poses().size(), 1u);
}

TEST(PoseServer, BadRequestsGetErrorsAndTheConnectionStaysUsable) {
  PoseServerHarness harness;
  harness.service().SetLatestPose(SyntheticPose(3));
  auto client = Connect(harness);
  const std::pair<const char*, const char*> cases[] = {
      {"{not json", "malformed_json"},
      {"\xff\xfe garbage", "malformed_json"},
      {"[1,2,3]", "not_an_object"},
      {"42", "not_an_object"},
      {"{\"id\":1}", "missing_request"},
      {"{\"request\":5}", "missing_request"},
      {"{\"request\":\"fly\"}", "unknown_request"},
      {"", "malformed_json"},
  };
  for (const auto& [line, code] : cases) {
    ASSERT_TRUE(client->SendLine(line));
    const json reply = client->ReadJson();
    EXPECT_EQ(ClassOf(reply), "ERROR") << line;
    EXPECT_EQ(reply["code"], code) << line;
  }
  // Unknown fields are ignored; \r\n line ends are accepted.
  ASSERT_TRUE(client->SendRaw("{\"request\":\"get_pose\",\"future_field\":[1]}\r\n"));
  EXPECT_EQ(ClassOf(client->ReadJson()), "POSE");
  const Values counters = harness.server().Counters();
  EXPECT_EQ(counters.requests_malformed, 7u);
  EXPECT_EQ(counters.requests_unknown, 1u);
  EXPECT_EQ(counters.requests, 9u);
}

TEST(PoseServer, AnOverLongLineIsDiscardedAndTheConnectionStaysUsable) {
  PoseServerOptions options = PoseServerHarness::TestOptions();
  options.max_request_line_bytes = 256;
  PoseServerHarness harness(options);
  harness.service().SetLatestPose(SyntheticPose(5));
  auto client = Connect(harness);
  // 100 kB in one line (more than the server reads at once), then a good request in the same write.
  ASSERT_TRUE(
      client->SendRaw("{\"request\":\"" + std::string(100000, 'x') + "\"}\n{\"request\":\"get_pose\"}\n"));
  const json error = client->ReadJson();
  EXPECT_EQ(error["code"], "line_too_long");
  EXPECT_EQ(ClassOf(client->ReadJson()), "POSE");
  EXPECT_EQ(harness.server().Counters().request_lines_too_long, 1u);
  // A line of exactly the limit is accepted.
  const std::string padded = "{\"request\":\"get_pose\",\"pad\":\"" + std::string(256 - 31, 'p') + "\"}";
  ASSERT_EQ(padded.size(), 256u);
  ASSERT_TRUE(client->SendLine(padded));
  EXPECT_EQ(ClassOf(client->ReadJson()), "POSE");
}

TEST(PoseServer, ConnectionsOverTheLimitGetAnErrorAndAreClosed) {
  PoseServerOptions options = PoseServerHarness::TestOptions();
  options.max_clients = 2;
  PoseServerHarness harness(options);
  auto first = Connect(harness);
  auto second = Connect(harness);
  LineClient third;
  ASSERT_TRUE(third.ConnectTcp(harness.tcp_port()));
  const json error = third.ReadJson();
  EXPECT_EQ(error["code"], "too_many_clients");
  EXPECT_TRUE(third.WaitForEof());
  EXPECT_EQ(harness.server().Counters().clients_rejected, 1u);
  first->Close();
  ASSERT_TRUE(harness.WaitFor([](const Values& v) { return v.clients_connected == 1; }));
  auto fourth = Connect(harness);
  EXPECT_EQ(ClassOf(fourth->Request({{"request", "status"}})), "STATUS");
}

TEST(PoseServer, HundredConcurrentClientsAllReceiveEveryPose) {
  PoseServerHarness harness;
  std::vector<std::unique_ptr<LineClient>> clients;
  for (int i = 0; i < 100; ++i) {
    clients.push_back(std::make_unique<LineClient>());
    const bool connected = i % 2 == 0 ? clients.back()->ConnectUnix(harness.socket_path())
                                      : clients.back()->ConnectTcp(harness.tcp_port());
    ASSERT_TRUE(connected) << i;
    ASSERT_EQ(ClassOf(clients.back()->ReadJson()), "VERSION") << i;
    ASSERT_EQ(ClassOf(clients.back()->Request({{"request", "subscribe"}})), "SUBSCRIBED") << i;
  }
  EXPECT_EQ(harness.server().Counters().clients_connected, 100u);
  constexpr std::uint64_t kPoses = 100;
  for (std::uint64_t seq = 1; seq <= kPoses; ++seq) harness.server().PublishPose(SyntheticPose(seq));
  for (std::size_t i = 0; i < clients.size(); ++i) {
    for (std::uint64_t seq = 1; seq <= kPoses; ++seq) {
      const json pose = clients[i]->ReadJson();
      ASSERT_EQ(SeqOf(pose), seq) << "client " << i;
    }
  }
  EXPECT_EQ(harness.server().Counters().poses_sent, 100u * kPoses);
  EXPECT_EQ(harness.server().Counters().clients_dropped_slow, 0u);
}

TEST(PoseServer, AClientThatNeverReadsIsDroppedAndTheOthersMissNothing) {
  PoseServerOptions options = PoseServerHarness::TestOptions();
  options.max_client_buffer_bytes = 64 * 1024;
  PoseServerHarness harness(options);
  auto stalled = Connect(harness, /*receive_buffer_bytes=*/4096);
  stalled->Request({{"request", "subscribe"}});
  auto reader = Connect(harness);
  reader->Request({{"request", "subscribe"}});

  constexpr std::uint64_t kPoses = 4000;
  std::atomic<std::uint64_t> last_received{0};
  std::atomic<bool> in_order{true};
  std::thread reading([&] {
    for (std::uint64_t seq = 1; seq <= kPoses; ++seq) {
      const json pose = reader->ReadJson();
      if (SeqOf(pose) != seq) {
        ADD_FAILURE() << "expected seq " << seq << ", got " << pose;
        in_order = false;
        return;
      }
      last_received = seq;
    }
  });
  for (std::uint64_t seq = 1; seq <= kPoses; ++seq) {
    // Flow control by the test (not by time): the reader stays within 50 poses (~28 kB) of the publisher.
    while (in_order && last_received + 50 < seq) std::this_thread::sleep_for(std::chrono::microseconds(100));
    harness.server().PublishPose(SyntheticPose(seq));
  }
  reading.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(last_received, kPoses);
  const Values counters = harness.server().Counters();
  EXPECT_EQ(counters.clients_dropped_slow, 1u);
  EXPECT_EQ(counters.clients_connected, 1u);
  EXPECT_TRUE(stalled->WaitForEof());
}

TEST(PoseServer, AClientLeavingMidStreamDoesNotRaiseSigpipe) {
  PoseServerHarness harness;
  for (int round = 0; round < 20; ++round) {
    auto client = Connect(harness);
    client->Request({{"request", "subscribe"}});
    for (std::uint64_t seq = 1; seq <= 200; ++seq) harness.server().PublishPose(SyntheticPose(seq));
    client->Close();  // With unread data: the server's next writes fail with EPIPE / ECONNRESET.
  }
  for (std::uint64_t seq = 1; seq <= 200; ++seq) harness.server().PublishPose(SyntheticPose(seq));
  ASSERT_TRUE(harness.WaitFor([](const Values& v) { return v.clients_connected == 0; }));
  auto last = Connect(harness);
  EXPECT_EQ(ClassOf(last->Request({{"request", "status"}})), "STATUS");
}

TEST(PoseServer, AReplyAfterTheClientLeftIsDropped) {
  PoseServerHarness harness;
  harness.service().set_defer_replies(true);
  auto client = Connect(harness);
  ASSERT_TRUE(client->SendLine(R"({"request":"save_map","name":"late"})"));
  ASSERT_TRUE(
      harness.WaitFor([&](const Values&) { return harness.service().saved_map_names().size() == 1; }));
  client->Close();
  ASSERT_TRUE(harness.WaitFor([](const Values& v) { return v.clients_connected == 0; }));
  std::thread other([&] { EXPECT_EQ(harness.service().CompletePending(), 1); });  // From another thread.
  other.join();
  auto next = Connect(harness);
  EXPECT_EQ(ClassOf(next->Request({{"request", "status"}})), "STATUS");
}

TEST(PoseServer, RemovesAStaleSocketFile) {
  const std::string path = (std::filesystem::temp_directory_path() / "wsdf-stale-pose.sock").string();
  ::unlink(path.c_str());
  {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
    ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0);
    ::close(fd);  // Leaves the file behind, as a crashed daemon would.
  }
  PoseServerOptions options = PoseServerHarness::TestOptions();
  options.unix_socket_path = path;
  {
    PoseServerHarness harness(options);
    EXPECT_EQ(harness.start_error(), "");
    auto client = Connect(harness);
    // A second server on the same path refuses: somebody listens there.
    PoseServerHarness second(options);
    EXPECT_THAT(second.start_error(), ::testing::HasSubstr("another process is listening"));
    EXPECT_EQ(ClassOf(client->Request({{"request", "status"}})), "STATUS");
  }
  EXPECT_FALSE(std::filesystem::exists(path));  // Stop removes it.
}

TEST(PoseServer, RefusesToReplaceAFileThatIsNotASocket) {
  const std::string path = (std::filesystem::temp_directory_path() / "wsdf-not-a-socket").string();
  std::ofstream(path) << "precious";
  PoseServerOptions options = PoseServerHarness::TestOptions();
  options.unix_socket_path = path;
  {
    PoseServerHarness harness(options);
    EXPECT_THAT(harness.start_error(), ::testing::HasSubstr("not a socket"));
  }
  std::ifstream in(path);
  std::string contents;
  in >> contents;
  EXPECT_EQ(contents, "precious");
  ::unlink(path.c_str());
}

TEST(PoseServer, TcpBindsLoopbackByDefault) {
  PoseServerHarness harness;
  EXPECT_EQ(harness.server().options().tcp_bind_address, "127.0.0.1");
  LineClient client;
  ASSERT_TRUE(client.ConnectTcp(harness.tcp_port()));
  EXPECT_EQ(ClassOf(client.ReadJson()), "VERSION");
}

}  // namespace
}  // namespace wsdf::daemon
