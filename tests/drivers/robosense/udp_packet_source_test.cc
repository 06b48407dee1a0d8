#include "drivers/robosense/udp_packet_source.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // Inside Asio's headers.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#pragma GCC diagnostic pop

#include "drivers/robosense/robosense_driver.h"
#include "drivers/robosense/robosense_packet_encoder.h"

namespace wsdf {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;

UdpSourceOptions LoopbackOptions() {
  UdpSourceOptions options;
  options.bind_address = "127.0.0.1";
  options.ports = {0, 0};  // Ephemeral MSOP and DIFOP ports.
  options.receive_buffer_bytes = 1 << 20;
  options.data_timeout_s = 0.05;
  return options;
}

robosense::RoboSensePacketEncoder::Packet MsopPacket(int index) {
  robosense::MsopPacketContents contents;
  for (std::size_t k = 0; k < robosense::kBlocksPerPacket; ++k) {
    contents.blocks[k].azimuth_cdeg =
        static_cast<std::uint16_t>(((index * 12 + static_cast<int>(k)) * 40) % 36000);
    contents.blocks[k].distance_raw.fill(2000);  // 10 m.
  }
  return robosense::RoboSensePacketEncoder(robosense::RoboSenseModel::kRs16).EncodeMsop(contents);
}

TEST(UdpPacketSourceTest, AllLoopbackPacketsArriveDecoded) {
  asio::io_context io;
  std::vector<LidarFrame> frames;
  robosense::RoboSenseDriverOptions driver_options;
  UdpSourceOptions options = LoopbackOptions();
  std::unique_ptr<robosense::RoboSenseDriver> driver;
  UdpPacketSource source(io, options,
                         [&](SensorTime t, std::uint16_t port, std::span<const std::uint8_t> bytes) {
                           driver->OnPacket(port, bytes, t);
                         });
  ASSERT_EQ(source.Start(), "");
  driver_options.msop_port = source.bound_port(0);
  driver_options.difop_port = source.bound_port(1);
  driver = std::make_unique<robosense::RoboSenseDriver>(
      driver_options, [&](LidarFrame&& frame) { frames.push_back(std::move(frame)); });
  EXPECT_GT(source.granted_receive_buffer_bytes(), 0);

  constexpr int kPackets = 151;  // Two full turns at 4.8 deg per packet, then the next crossing.
  udp::socket sender(io, udp::endpoint(udp::v4(), 0));
  const udp::endpoint msop(asio::ip::make_address("127.0.0.1"), source.bound_port(0));
  const udp::endpoint difop(asio::ip::make_address("127.0.0.1"), source.bound_port(1));
  sender.send_to(asio::buffer(robosense::RoboSensePacketEncoder(robosense::RoboSenseModel::kRs16)
                                  .EncodeDifop(robosense::DifopContents{})),
                 difop);
  for (int i = 0; i < kPackets; ++i) {
    sender.send_to(asio::buffer(MsopPacket(i)), msop);
    // Drain as we go so the test does not depend on the socket buffer size.
    io.poll();
  }
  // A bounded wait: a datagram lost on loopback fails the test within 10 s instead of hanging it until
  // CTest's timeout.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (source.stats().datagrams < kPackets + 1 && std::chrono::steady_clock::now() < deadline) {
    io.run_one_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(source.stats().datagrams, static_cast<decltype(source.stats().datagrams)>(kPackets + 1))
      << "datagrams did not arrive within 10 s";
  source.Stop();
  io.poll();
  EXPECT_EQ(driver->stats().msop_packets, static_cast<std::uint64_t>(kPackets));
  EXPECT_EQ(driver->stats().difop_packets, 1u);
  EXPECT_EQ(driver->stats().packet_gaps, 0u);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].points.size(), 75u * robosense::kPointsPerPacket);
}

TEST(UdpPacketSourceTest, ADatagramThatWaitedInTheSocketKeepsItsArrivalTime) {
  asio::io_context io;
  std::vector<SensorTime> stamps;
  UdpPacketSource source(
      io, LoopbackOptions(),
      [&](SensorTime t, std::uint16_t, std::span<const std::uint8_t>) { stamps.push_back(t); });
  ASSERT_EQ(source.Start(), "");
  const auto now = [] {
    return SensorTime(
        std::chrono::duration_cast<SensorDuration>(std::chrono::system_clock::now().time_since_epoch()));
  };
  // Linux turns receive stamping on in deferred work once a socket asks for it: a datagram that arrives
  // before that is stamped when read. A daemon's sockets are open long before that matters; here, wait.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  udp::socket sender(io, udp::endpoint(udp::v4(), 0));
  const SensorTime sent = now();
  sender.send_to(asio::buffer(MsopPacket(0)),
                 udp::endpoint(asio::ip::make_address("127.0.0.1"), source.bound_port(0)));
  // The receiving thread is late by 300 ms (descheduled, or busy with the previous frame).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const SensorTime read = now();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (stamps.empty() && std::chrono::steady_clock::now() < deadline)
    io.run_one_for(std::chrono::milliseconds(100));
  ASSERT_EQ(stamps.size(), 1u);
  EXPECT_EQ(source.stats().host_stamped, 0u);
  EXPECT_GE(stamps[0], sent - std::chrono::milliseconds(1));
  // Stamped when it arrived, not when it was read 300 ms later.
  EXPECT_LT(stamps[0], read - std::chrono::milliseconds(150));
}

TEST(UdpPacketSourceTest, EmptyAndOversizedGarbageDatagramsAreDeliveredAsTheyCame) {
  // The receive path hands every datagram on (the decoder refuses garbage, counted there): an empty one
  // as an empty payload, a 60 kB one whole; neither is an error of the source.
  asio::io_context io;
  std::vector<std::size_t> sizes;
  UdpPacketSource source(
      io, LoopbackOptions(),
      [&](SensorTime, std::uint16_t, std::span<const std::uint8_t> bytes) { sizes.push_back(bytes.size()); });
  ASSERT_EQ(source.Start(), "");
  udp::socket sender(io, udp::endpoint(udp::v4(), 0));
  const udp::endpoint msop(asio::ip::make_address("127.0.0.1"), source.bound_port(0));
  sender.send_to(asio::buffer(std::vector<std::uint8_t>{}), msop);
  sender.send_to(asio::buffer(std::vector<std::uint8_t>(60000, 0xAB)), msop);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (sizes.size() < 2 && std::chrono::steady_clock::now() < deadline)
    io.run_one_for(std::chrono::milliseconds(100));
  ASSERT_EQ(sizes, (std::vector<std::size_t>{0, 60000}));
  EXPECT_EQ(source.stats().receive_errors, 0u);
  EXPECT_EQ(source.stats().datagrams, 2u);
}

TEST(UdpPacketSourceTest, ReportsTimeoutWhenNoDataArrives) {
  asio::io_context io;
  std::vector<UdpSourceStatus> statuses;
  UdpPacketSource source(
      io, LoopbackOptions(), [](SensorTime, std::uint16_t, std::span<const std::uint8_t>) {},
      [&](UdpSourceStatus status) {
        statuses.push_back(status);
        io.stop();
      });
  ASSERT_EQ(source.Start(), "");
  io.run();  // Returns once the timeout status has been reported (no wall-clock assertion).
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0], UdpSourceStatus::kTimeout);
  EXPECT_EQ(source.stats().timeouts, 1u);
}

TEST(UdpPacketSourceTest, BindConflictIsAnError) {
  asio::io_context io;
  udp::socket holder(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  UdpSourceOptions options = LoopbackOptions();
  options.ports = {holder.local_endpoint().port()};
  UdpPacketSource source(io, options, [](SensorTime, std::uint16_t, std::span<const std::uint8_t>) {});
  // SO_REUSEADDR does not allow two unicast UDP binds to the same port on Linux without SO_REUSEPORT.
  EXPECT_NE(source.Start(), "");
}

TEST(UdpPacketSourceTest, OptionsValidate) {
  UdpSourceOptions options;
  EXPECT_EQ(options.Validate(), "");
  options.bind_address = "not-an-address";
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.multicast_group = "192.168.1.1";
  EXPECT_NE(options.Validate(), "");
  options.multicast_group = "239.1.2.3";
  EXPECT_EQ(options.Validate(), "");
  options.data_timeout_s = 0.0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf
