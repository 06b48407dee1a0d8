// Packet loss of UdpPacketSource on loopback at the RS-16's real rate: 750 MSOP packets/s (one every
// 1.332 ms, paced with sleep_until) for 4 s, received on a second thread and decoded by the driver.
//   robosense_udp_loss_bench
// Reports sent, received, decoded and lost packets as counters (target: lost = 0).

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <thread>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // Inside Asio's headers.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#pragma GCC diagnostic pop

#include "drivers/robosense/robosense_driver.h"
#include "drivers/robosense/robosense_packet_encoder.h"
#include "drivers/robosense/udp_packet_source.h"

namespace {

namespace asio = boost::asio;
using namespace wsdf::robosense;

RoboSensePacketEncoder::Packet Packet(int index) {
  MsopPacketContents contents;
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    contents.blocks[k].azimuth_cdeg =
        static_cast<std::uint16_t>(((index * 12 + static_cast<int>(k)) * 40) % 36000);
    contents.blocks[k].distance_raw.fill(2000);
  }
  return RoboSensePacketEncoder(RoboSenseModel::kRs16).EncodeMsop(contents);
}

void BM_UdpLoopbackLossAt750PacketsPerSecond(benchmark::State& state) {
  constexpr int kPackets = 3000;  // 4 s at 750 packets/s.
  constexpr auto kPeriod = std::chrono::microseconds(1332);
  for (auto _ : state) {
    asio::io_context io;
    wsdf::UdpSourceOptions options;
    options.bind_address = "127.0.0.1";
    options.ports = {0, 0};
    RoboSenseDriver* driver_ptr = nullptr;
    wsdf::UdpPacketSource source(
        io, options, [&](wsdf::SensorTime t, std::uint16_t port, std::span<const std::uint8_t> bytes) {
          driver_ptr->OnPacket(port, bytes, t);
        });
    if (!source.Start().empty()) {
      state.SkipWithError("cannot bind");
      return;
    }
    RoboSenseDriverOptions driver_options;
    driver_options.msop_port = source.bound_port(0);
    driver_options.difop_port = source.bound_port(1);
    RoboSenseDriver driver(driver_options, nullptr);
    driver_ptr = &driver;
    std::thread receiver([&] { io.run(); });

    asio::io_context sender_io;
    asio::ip::udp::socket sender(sender_io, asio::ip::udp::endpoint(asio::ip::udp::v4(), 0));
    const asio::ip::udp::endpoint target(asio::ip::make_address("127.0.0.1"), source.bound_port(0));
    auto due = std::chrono::steady_clock::now();
    for (int i = 0; i < kPackets; ++i) {
      sender.send_to(asio::buffer(Packet(i)), target);
      due += kPeriod;
      std::this_thread::sleep_until(due);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // Let the last datagrams land.
    io.stop();
    receiver.join();
    const auto received = source.stats().datagrams.load();
    state.counters["sent"] = kPackets;
    state.counters["received"] = static_cast<double>(received);
    state.counters["decoded"] = static_cast<double>(driver.stats().msop_packets);
    state.counters["lost"] = static_cast<double>(kPackets) - static_cast<double>(received);
  }
}
BENCHMARK(BM_UdpLoopbackLossAt750PacketsPerSecond)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
