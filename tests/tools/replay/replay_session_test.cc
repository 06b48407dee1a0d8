#include "tools/replay/replay_session.h"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include <netinet/in.h>

#include <gtest/gtest.h>

#include "drivers/robosense/pcap_writer.h"

namespace wsdf::replay {
namespace {

/// What a receiver got: (socket index, first payload byte) in arrival order.
struct Arrival {
  int socket = 0;
  std::uint8_t tag = 0;
  std::chrono::steady_clock::time_point at{};
};

/// A UDP socket on an ephemeral loopback port and an AF_UNIX datagram socket, read by a thread.
class Receivers {
 public:
  explicit Receivers(const std::filesystem::path& unix_path) : unix_path_(unix_path) {
    udp_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(udp_, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    socklen_t length = sizeof address;
    ::getsockname(udp_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
    unix_ = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    sockaddr_un local{};
    local.sun_family = AF_UNIX;
    std::strncpy(local.sun_path, unix_path.c_str(), sizeof local.sun_path - 1);
    std::filesystem::remove(unix_path);
    EXPECT_EQ(::bind(unix_, reinterpret_cast<sockaddr*>(&local), sizeof local), 0);
    thread_ = std::thread([this] { Loop(); });
  }
  ~Receivers() {
    done_ = true;
    thread_.join();
    ::close(udp_);
    ::close(unix_);
    std::filesystem::remove(unix_path_);
  }
  std::uint16_t port() const { return port_; }
  /// Waits until `count` datagrams arrived or 5 s passed.
  std::vector<Arrival> Wait(std::size_t count) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < end) {
      {
        std::lock_guard lock(mutex_);
        if (arrivals_.size() >= count) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::lock_guard lock(mutex_);
    return arrivals_;
  }

 private:
  void Loop() {
    std::array<pollfd, 2> fds{pollfd{udp_, POLLIN, 0}, pollfd{unix_, POLLIN, 0}};
    while (!done_) {
      if (::poll(fds.data(), fds.size(), 10) <= 0) continue;
      for (int i = 0; i < 2; ++i) {
        if ((fds[static_cast<std::size_t>(i)].revents & POLLIN) == 0) continue;
        std::array<std::uint8_t, 2048> buffer{};
        const ssize_t n = ::recv(fds[static_cast<std::size_t>(i)].fd, buffer.data(), buffer.size(), 0);
        if (n <= 0) continue;
        // UDP: the payload's first byte; CAN: the first data byte of the 16-byte can_frame image.
        const std::uint8_t tag = i == 0 ? buffer[0] : buffer[8];
        std::lock_guard lock(mutex_);
        arrivals_.push_back({i, tag, std::chrono::steady_clock::now()});
      }
    }
  }

  std::filesystem::path unix_path_;
  int udp_ = -1, unix_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> done_{false};
  std::mutex mutex_;
  std::vector<Arrival> arrivals_;
  std::thread thread_;
};

class ReplaySessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wsdf_replay_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
    // UDP datagrams tagged 1, 3, 5 at 0, 20, 40 ms to port 6699; CAN frames tagged 2, 4 at 10, 30 ms.
    std::string error;
    {
      std::unique_ptr<PcapWriter> writer = PcapWriter::Open((dir_ / "a.pcap").string(), {}, &error);
      ASSERT_TRUE(writer) << error;
      for (const int tag : {1, 3, 5}) {
        const std::array<std::uint8_t, 4> payload{static_cast<std::uint8_t>(tag), 0, 0, 0};
        ASSERT_TRUE(writer->Write(At((tag - 1) * 10), 6699, payload));
      }
    }
    std::ofstream(dir_ / "a.log") << "(1700000000.010000) can0 181#02000000\n"
                                  << "(1700000000.030000) can0 181#04000000\n";
    options_.pcap = (dir_ / "a.pcap").string();
    options_.candump = (dir_ / "a.log").string();
    options_.can_target = "unix:" + (dir_ / "can.sock").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static SensorTime At(int ms) { return SensorTimeFromSeconds(1'700'000'000.0 + ms * 1e-3); }

  std::filesystem::path dir_;
  ReplayOptions options_;
  std::atomic<bool> stop_{false};
};

TEST_F(ReplaySessionTest, SendsEverythingAtMaximumSpeed) {
  Receivers receivers(dir_ / "can.sock");
  options_.udp.port_map[6699] = receivers.port();
  options_.speed = 0.0;
  std::string error;
  std::unique_ptr<ReplaySession> session = ReplaySession::Open(options_, &stop_, &error);
  ASSERT_TRUE(session) << error;
  EXPECT_EQ(session->Run(), "");
  const std::vector<Arrival> arrivals = receivers.Wait(5);
  ASSERT_EQ(arrivals.size(), 5u);
  std::vector<int> udp_tags, can_tags;
  for (const Arrival& arrival : arrivals) (arrival.socket == 0 ? udp_tags : can_tags).push_back(arrival.tag);
  EXPECT_EQ(udp_tags, (std::vector<int>{1, 3, 5}));
  EXPECT_EQ(can_tags, (std::vector<int>{2, 4}));
  const ReplayStats& stats = session->stats();
  EXPECT_EQ(stats.udp_sent, 3u);
  EXPECT_EQ(stats.can_sent, 2u);
  EXPECT_EQ(stats.udp_send_errors + stats.can_send_errors, 0u);
  EXPECT_NEAR(stats.log_seconds, 0.04, 1e-6);
  EXPECT_FALSE(stats.stopped);
}

TEST_F(ReplaySessionTest, MergesBothStreamsInTimeOrderWithAbsoluteDeadlines) {
  Receivers receivers(dir_ / "can.sock");
  options_.udp.port_map[6699] = receivers.port();
  options_.speed = 0.2;  // 40 ms of log take 200 ms.
  std::string error;
  std::unique_ptr<ReplaySession> session = ReplaySession::Open(options_, &stop_, &error);
  ASSERT_TRUE(session) << error;
  const auto started = std::chrono::steady_clock::now();
  EXPECT_EQ(session->Run(), "");
  const std::vector<Arrival> arrivals = receivers.Wait(5);
  ASSERT_EQ(arrivals.size(), 5u);
  // 50 ms apart on the host: the two sockets' arrivals interleave in log order.
  for (std::size_t i = 0; i < arrivals.size(); ++i) {
    EXPECT_EQ(arrivals[i].tag, i + 1);
    EXPECT_EQ(arrivals[i].socket, i % 2 == 0 ? 0 : 1);
  }
  // Deadlines are never early: the last record's deadline is 200 ms after the first's, which is no earlier
  // than the start, and a datagram arrives after it was sent. (Measured from the start, not from the first
  // arrival: the first datagram's own receive delay shortened that interval to 194.9 ms on a loaded CI run.)
  EXPECT_GE(arrivals.back().at - started, std::chrono::milliseconds(200));
  EXPECT_GE(session->stats().wall_seconds, 0.2);
  const ReplayTimeMap map = session->time_map();
  EXPECT_EQ(map.speed, 0.2);
  EXPECT_EQ(map.log_t0_ns, At(0).time_since_epoch().count());
  ASSERT_EQ(map.samples.size(), 1u);  // Every 10th datagram: the first.
  EXPECT_EQ(map.samples[0].second, At(0).time_since_epoch().count());
  EXPECT_GE(map.samples[0].first, map.host_t0_ns);
}

TEST_F(ReplaySessionTest, AStopRequestEndsTheReplay) {
  Receivers receivers(dir_ / "can.sock");
  options_.udp.port_map[6699] = receivers.port();
  stop_ = true;
  std::string error;
  std::unique_ptr<ReplaySession> session = ReplaySession::Open(options_, &stop_, &error);
  ASSERT_TRUE(session) << error;
  EXPECT_EQ(session->Run(), "");
  EXPECT_TRUE(session->stats().stopped);
  EXPECT_EQ(session->stats().udp_sent + session->stats().can_sent, 0u);
}

TEST_F(ReplaySessionTest, AMissingReceiverIsCountedNotFatal) {
  options_.speed = 0.0;
  options_.pcap.clear();
  std::string error;
  std::unique_ptr<ReplaySession> session = ReplaySession::Open(options_, &stop_, &error);
  ASSERT_TRUE(session) << error;
  EXPECT_EQ(session->Run(), "");
  EXPECT_EQ(session->stats().can_send_errors, 2u);
  EXPECT_NE(session->first_send_error().find("can.sock"), std::string::npos);
}

TEST_F(ReplaySessionTest, BadOptionsAndInputsAreErrors) {
  std::string error;
  ReplayOptions options = options_;
  options.udp.host = "192.0.2.1";
  EXPECT_FALSE(ReplaySession::Open(options, &stop_, &error));
  EXPECT_NE(error.find("loopback"), std::string::npos);
  options = options_;
  options.udp.host = "localhost";  // Numeric addresses only.
  EXPECT_FALSE(ReplaySession::Open(options, &stop_, &error));
  options = options_;
  options.can_target.clear();
  EXPECT_FALSE(ReplaySession::Open(options, &stop_, &error));
  options = options_;
  options.pcap = (dir_ / "missing.pcap").string();
  EXPECT_FALSE(ReplaySession::Open(options, &stop_, &error));
  options = options_;
  options.candump = (dir_ / "missing.log").string();
  EXPECT_FALSE(ReplaySession::Open(options, &stop_, &error));
  options = options_;
  options.can_target = "unix:";
  EXPECT_FALSE(ReplaySession::Open(options, &stop_, &error));
  options = {};
  EXPECT_FALSE(ReplaySession::Open(options, &stop_, &error));
  EXPECT_NE(error.find("nothing to replay"), std::string::npos);
}

}  // namespace
}  // namespace wsdf::replay
