// MSOP decoding throughput (target: >= 100,000 packets/s on one core; the sensor sends ~750/s).
//   robosense_decode_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "drivers/robosense/pcap_packet_source.h"
#include "drivers/robosense/robosense_driver.h"
#include "drivers/robosense/robosense_msop_decoder.h"
#include "drivers/robosense/robosense_packet_encoder.h"

namespace {

using namespace wsdf::robosense;

std::vector<std::vector<std::uint8_t>> RealHeliosPackets() {
  std::vector<std::vector<std::uint8_t>> packets;
  wsdf::PcapSourceOptions options;
  options.rate = 0.0;
  options.ports = {6699};
  std::string error;
  auto source = wsdf::PcapPacketSource::Open(std::string(WSDF_TEST_DATA_DIR) + "/robosense/helios16p.pcap",
                                             options, &error);
  if (source) {
    source->Run([&](wsdf::SensorTime, std::uint16_t, std::span<const std::uint8_t> payload) {
      packets.emplace_back(payload.begin(), payload.end());
    });
  }
  return packets;
}

std::vector<RoboSensePacketEncoder::Packet> SyntheticRs16Packets() {
  std::vector<RoboSensePacketEncoder::Packet> packets;
  const RoboSensePacketEncoder encoder(RoboSenseModel::kRs16);
  for (int i = 0; i < 75; ++i) {
    MsopPacketContents contents;
    for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
      contents.blocks[k].azimuth_cdeg =
          static_cast<std::uint16_t>(((i * 12 + static_cast<int>(k)) * 40) % 36000);
      for (std::size_t j = 0; j < kRecordsPerBlock; ++j) {
        contents.blocks[k].distance_raw[j] = static_cast<std::uint16_t>(200 + 37 * j + 11 * k);
      }
    }
    packets.push_back(encoder.EncodeMsop(contents));
  }
  return packets;
}

template <typename Packets>
void DecodeLoop(benchmark::State& state, RoboSenseModel model, const Packets& packets) {
  if (packets.empty()) {
    state.SkipWithError("no packets");
    return;
  }
  RoboSenseMsopDecoder decoder(model);
  DecodedMsopPacket out;
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    decoder.Decode(packets[i], &out);
    points += out.points.size();
    benchmark::DoNotOptimize(out.points.data());
    i = (i + 1) % packets.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["points_per_packet"] =
      static_cast<double>(points) / static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}

void BM_DecodeMsopHeliosRealCapture(benchmark::State& state) {
  static const auto packets = RealHeliosPackets();
  DecodeLoop(state, RoboSenseModel::kHelios16P, packets);
}
BENCHMARK(BM_DecodeMsopHeliosRealCapture);

void BM_DecodeMsopRs16Synthetic(benchmark::State& state) {
  static const auto packets = SyntheticRs16Packets();
  DecodeLoop(state, RoboSenseModel::kRs16, packets);
}
BENCHMARK(BM_DecodeMsopRs16Synthetic);

// Decoding plus frame assembly, as the daemon runs it.
void BM_DriverOnPacketHeliosRealCapture(benchmark::State& state) {
  static const auto packets = RealHeliosPackets();
  RoboSenseDriverOptions options;
  options.model = RoboSenseModel::kHelios16P;
  std::size_t frames = 0;
  RoboSenseDriver driver(options, [&](wsdf::LidarFrame&& frame) {
    ++frames;
    benchmark::DoNotOptimize(frame.points.data());
  });
  std::size_t i = 0;
  for (auto _ : state) {
    driver.OnPacket(6699, packets[i], wsdf::SensorTime{});
    i = (i + 1) % packets.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_DriverOnPacketHeliosRealCapture);

}  // namespace

BENCHMARK_MAIN();
