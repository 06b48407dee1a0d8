#include "daemon/live_view/live_view_server.h"

#include <sys/socket.h>
#include <sys/time.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "daemon/live_view/beast_includes.h"
#include "daemon/live_view/foxglove_wire.h"
#include "tests/daemon/server/fake_daemon_service.h"

namespace wsdf::daemon {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using boost::asio::ip::tcp;
using nlohmann::json;

constexpr const char* kPage = "<!DOCTYPE html><title>test page</title>";

/// A LiveViewServer on 127.0.0.1 (a free port) with a FakeDaemonService, its io_context on its own thread.
class Harness {
 public:
  Harness() {
    LiveViewOptions options;
    options.enabled = true;
    options.port = 0;
    options.status_period_s = 0.1;
    options.map_period_s = 0.1;
    server_ = LiveViewServer::Create(io_, options, &service_, kPage);
    start_error_ = server_->Start();
    thread_ = std::thread([this] {
      auto guard = boost::asio::make_work_guard(io_);
      io_.run();
    });
  }
  ~Harness() {
    server_->Stop();
    io_.stop();
    thread_.join();
  }
  LiveViewServer& server() { return *server_; }
  FakeDaemonService& service() { return service_; }
  const std::string& start_error() const { return start_error_; }
  /// Polls the server's counters until `predicate` holds or 20 s pass.
  template <typename Predicate>
  bool WaitForCounters(Predicate predicate) {
    for (int i = 0; i < 2000; ++i) {
      if (predicate(server_->CountersJson())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

 private:
  FakeDaemonService service_;
  boost::asio::io_context io_;
  std::shared_ptr<LiveViewServer> server_;
  std::string start_error_;
  std::thread thread_;
};

/// Connects a blocking TCP socket whose reads time out after 20 s (a broken server fails, never hangs).
void Connect(tcp::socket& socket, unsigned short port) {
  socket.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  timeval timeout{20, 0};
  ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
}

/// A blocking WebSocket client.
class Client {
 public:
  /// Handshakes offering `protocols` (comma-separated); the server's answer is in response().
  beast::error_code Open(unsigned short port, const std::string& protocols) {
    Connect(ws_.next_layer(), port);
    ws_.set_option(websocket::stream_base::decorator([protocols](websocket::request_type& request) {
      request.set(http::field::sec_websocket_protocol, protocols);
    }));
    beast::error_code error;
    ws_.handshake(response_, "127.0.0.1", "/", error);
    return error;
  }
  const websocket::response_type& response() const { return response_; }
  /// The next message; `*binary` tells its kind. Empty on a read error.
  std::string Read(bool* binary) {
    beast::flat_buffer buffer;
    beast::error_code error;
    ws_.read(buffer, error);
    if (error) return {};
    *binary = ws_.got_binary();
    return beast::buffers_to_string(buffer.data());
  }
  json ReadText() {
    bool binary = false;
    const std::string text = Read(&binary);
    EXPECT_FALSE(binary);
    return json::parse(text, nullptr, false);
  }
  void SendText(const json& message) {
    ws_.text(true);
    ws_.write(boost::asio::buffer(message.dump()));
  }
  void SendBinary(const std::string& bytes) {
    ws_.binary(true);
    ws_.write(boost::asio::buffer(bytes));
  }
  /// Reads the three messages sent on connect.
  void ReadGreeting() {
    for (const char* op : {"serverInfo", "advertise", "advertiseServices"}) EXPECT_EQ(ReadText()["op"], op);
  }

 private:
  boost::asio::io_context io_;
  websocket::stream<tcp::socket> ws_{io_};
  websocket::response_type response_;
};

std::uint32_t Uint32At(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value |= std::uint32_t{static_cast<std::uint8_t>(bytes[offset + i])} << (8 * i);
  return value;
}

std::uint64_t Uint64At(const std::string& bytes, std::size_t offset) {
  return std::uint64_t{Uint32At(bytes, offset)} | (std::uint64_t{Uint32At(bytes, offset + 4)} << 32);
}

LaserScan Scan(std::size_t beams) {
  LaserScan scan;
  scan.angle_min_rad = -3.0;
  scan.angle_increment_rad = 6.0 / static_cast<double>(beams);
  scan.range_max_m = 30.0f;
  scan.ranges_m.assign(beams, 5.123f);
  return scan;
}

TEST(LiveViewServer, HandshakeAnswersTheSubprotocolTheClientOffered) {
  Harness harness;
  ASSERT_EQ(harness.start_error(), "");
  for (const std::string protocol : {"foxglove.websocket.v1", "foxglove.sdk.v1"}) {
    Client client;
    ASSERT_FALSE(client.Open(harness.server().port(), protocol));
    EXPECT_EQ(client.response()[http::field::sec_websocket_protocol], protocol);
    client.ReadGreeting();
  }
  Client both;
  ASSERT_FALSE(both.Open(harness.server().port(), "foxglove.sdk.v1, foxglove.websocket.v1"));
  EXPECT_EQ(both.response()[http::field::sec_websocket_protocol], "foxglove.sdk.v1");
}

TEST(LiveViewServer, HandshakeOfferingNeitherIsRefusedWith400) {
  Harness harness;
  Client client;
  EXPECT_EQ(client.Open(harness.server().port(), "mqtt"), websocket::error::upgrade_declined);
  // The same upgrade request by hand, to see the server's answer.
  boost::asio::io_context io;
  tcp::socket socket(io);
  Connect(socket, harness.server().port());
  http::request<http::empty_body> request(http::verb::get, "/", 11);
  request.set(http::field::host, "127.0.0.1");
  request.set(http::field::connection, "Upgrade");
  request.set(http::field::upgrade, "websocket");
  request.set(http::field::sec_websocket_version, "13");
  request.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  request.set(http::field::sec_websocket_protocol, "mqtt, foxglove.websocket.v2");
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  EXPECT_EQ(response.result(), http::status::bad_request);
  EXPECT_NE(response.body().find("foxglove.websocket.v1"), std::string::npos);
  EXPECT_TRUE(harness.WaitForCounters([](const json& c) { return c.value("refused_subprotocol", 0) == 2; }));
}

TEST(LiveViewServer, ServesThePageOnGetSlashAnd404Elsewhere) {
  Harness harness;
  for (const auto& [target, status] : {std::pair<std::string, http::status>{"/", http::status::ok},
                                       {"/index.html", http::status::ok},
                                       {"/etc/passwd", http::status::not_found}}) {
    boost::asio::io_context io;
    tcp::socket socket(io);
    Connect(socket, harness.server().port());
    http::request<http::empty_body> request(http::verb::get, target, 11);
    request.set(http::field::host, "127.0.0.1");
    http::write(socket, request);
    beast::flat_buffer buffer;
    http::response<http::string_body> response;
    http::read(socket, buffer, response);
    EXPECT_EQ(response.result(), status) << target;
    if (status == http::status::ok) {
      EXPECT_EQ(response.body(), kPage);
      EXPECT_EQ(response[http::field::content_type], "text/html; charset=utf-8");
    }
  }
}

TEST(LiveViewServer, GreetsWithServerInfoChannelsAndServices) {
  Harness harness;
  Client client;
  ASSERT_FALSE(client.Open(harness.server().port(), "foxglove.websocket.v1"));
  const json info = client.ReadText();
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "wsdf-slamd");
  EXPECT_EQ(info["capabilities"], json::array({"services"}));
  const json advertise = client.ReadText();
  ASSERT_EQ(advertise["op"], "advertise");
  std::vector<std::string> topics;
  for (const json& channel : advertise["channels"]) {
    topics.push_back(channel["topic"]);
    EXPECT_EQ(channel["encoding"], "json");
    EXPECT_EQ(channel["schemaEncoding"], "jsonschema");
    EXPECT_TRUE(json::parse(channel["schema"].get<std::string>(), nullptr, false).is_object());
  }
  EXPECT_EQ(topics, (std::vector<std::string>{"/pose", "/tf", "/scan", "/map", "/trajectory", "/status"}));
  const json services = client.ReadText();
  ASSERT_EQ(services["op"], "advertiseServices");
  ASSERT_EQ(services["services"].size(), 3u);
  EXPECT_EQ(services["services"][2]["name"], "/set_pose");
}

TEST(LiveViewServer, SubscribersGetPosesAsMessageDataStampedWithTheScan) {
  Harness harness;
  Client client;
  ASSERT_FALSE(client.Open(harness.server().port(), "foxglove.websocket.v1"));
  client.ReadGreeting();
  client.SendText({{"op", "subscribe"}, {"subscriptions", {{{"id", 42}, {"channelId", 1}}}}});
  ASSERT_TRUE(harness.WaitForCounters([](const json& c) { return c.value("clients", 0) == 1; }));
  // The subscribe has been handled once a status message for a later subscription comes back.
  client.SendText({{"op", "subscribe"}, {"subscriptions", {{{"id", 43}, {"channelId", 6}}}}});
  bool binary = false;
  std::string frame = client.Read(&binary);
  ASSERT_TRUE(binary);
  EXPECT_EQ(Uint32At(frame, 1), 43u);  // the status
  const PoseMessage pose = SyntheticPose(7);
  harness.server().Publish(pose, Scan(10), false);
  do {
    frame = client.Read(&binary);
    ASSERT_TRUE(binary);
  } while (Uint32At(frame, 1) != 42u);
  EXPECT_EQ(static_cast<std::uint8_t>(frame[0]), kOpMessageData);
  EXPECT_EQ(Uint64At(frame, 5), static_cast<std::uint64_t>(pose.sensor_stamp_ns));
  const json message = json::parse(frame.substr(13));
  EXPECT_EQ(message["frame_id"], "map");
  EXPECT_NEAR(message["pose"]["position"]["x"].get<double>(), pose.x_m, 1e-12);
}

TEST(LiveViewServer, ServiceCallsReachTheDaemonAndBadOnesFail) {
  Harness harness;
  Client client;
  ASSERT_FALSE(client.Open(harness.server().port(), "foxglove.websocket.v1"));
  client.ReadGreeting();
  std::string call = EncodeServiceCallResponse(3, 99, "json", R"({"x":1.5,"y":-2,"yaw":0.5})");
  call[0] = static_cast<char>(kOpServiceCallRequest);
  client.SendBinary(call);
  bool binary = false;
  const std::string response = client.Read(&binary);
  ASSERT_TRUE(binary);
  EXPECT_EQ(static_cast<std::uint8_t>(response[0]), kOpServiceCallResponse);
  EXPECT_EQ(Uint32At(response, 1), 3u);
  EXPECT_EQ(Uint32At(response, 5), 99u);
  EXPECT_EQ(json::parse(response.substr(13 + 4))["ok"], true);
  ASSERT_EQ(harness.service().set_poses().size(), 1u);
  EXPECT_DOUBLE_EQ(harness.service().set_poses()[0][1], -2.0);

  std::string bad = EncodeServiceCallResponse(1, 100, "json", R"({"name":"../x"})");
  bad[0] = static_cast<char>(kOpServiceCallRequest);
  client.SendBinary(bad);
  const json failure = client.ReadText();
  EXPECT_EQ(failure["op"], "serviceCallFailure");
  EXPECT_EQ(failure["callId"], 100);
  EXPECT_TRUE(harness.service().saved_map_names().empty());

  client.SendText({{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", 999}}}}});
  const json status = client.ReadText();
  EXPECT_EQ(status["op"], "status");
  EXPECT_EQ(status["level"], 2);
  client.SendText(json("not an object"));
  EXPECT_EQ(client.ReadText()["op"], "status");
}

TEST(LiveViewServer, ASlowClientGetsTheLatestPoseNotABacklogAndDoesNotStallOthers) {
  Harness harness;
  Client slow;
  ASSERT_FALSE(slow.Open(harness.server().port(), "foxglove.websocket.v1"));
  slow.ReadGreeting();
  slow.SendText({{"op", "subscribe"},
                 {"subscriptions", {{{"id", 1}, {"channelId", 1}}, {{"id", 2}, {"channelId", 3}}}}});
  ASSERT_TRUE(harness.WaitForCounters([](const json& c) { return c.value("clients", 0) == 1; }));
  // The slow client reads nothing while 1000 poses with 2000-beam scans (~14 MB of JSON) are published.
  constexpr int kPoses = 1000;
  for (int i = 1; i <= kPoses; ++i)
    harness.server().Publish(SyntheticPose(static_cast<std::uint64_t>(i)), Scan(2000), false);
  ASSERT_TRUE(harness.WaitForCounters([](const json& c) { return c.value("replaced_messages", 0) > 100; }));
  // Another client is served meanwhile: it gets the latest pose at once.
  Client fast;
  ASSERT_FALSE(fast.Open(harness.server().port(), "foxglove.websocket.v1"));
  fast.ReadGreeting();
  fast.SendText({{"op", "subscribe"}, {"subscriptions", {{{"id", 5}, {"channelId", 1}}}}});
  bool binary = false;
  const std::string latest = fast.Read(&binary);
  ASSERT_TRUE(binary);
  EXPECT_EQ(Uint64At(latest, 5), static_cast<std::uint64_t>(SyntheticPose(kPoses).sensor_stamp_ns));
  // The slow client, reading again, ends with the latest pose having received far fewer than were published.
  int poses_received = 0;
  for (;;) {
    const std::string frame = slow.Read(&binary);
    ASSERT_FALSE(frame.empty()) << "read failed after " << poses_received << " poses";
    if (!binary || Uint32At(frame, 1) != 1u) continue;
    ++poses_received;
    if (Uint64At(frame, 5) == static_cast<std::uint64_t>(SyntheticPose(kPoses).sensor_stamp_ns)) break;
  }
  EXPECT_LT(poses_received, kPoses / 2);
  EXPECT_TRUE(harness.WaitForCounters([](const json& c) { return c.contains("dropped_slow"); }));
  EXPECT_EQ(harness.server().CountersJson()["dropped_slow"], 0);
}

}  // namespace
}  // namespace wsdf::daemon
