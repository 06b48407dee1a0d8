// Fuzzes a whole pcap/pcapng file through PcapPacketSource (libpcap, the BPF port filter, the
// Ethernet/VLAN/IPv4/UDP parser) into the RoboSense driver, as `wsdf-lidar-dump` and the replay do: any
// bytes open as a capture or fail with a message, never a crash. Byte 0 selects the model.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "drivers/robosense/pcap_packet_source.h"
#include "drivers/robosense/robosense_driver.h"
#include "fuzz/memory_file.h"

using namespace wsdf::robosense;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static wsdf::fuzz::MemoryFile file;
  if (size == 0) return 0;
  RoboSenseDriverOptions driver_options;
  driver_options.model = (data[0] & 0x01) ? RoboSenseModel::kHelios16P : RoboSenseModel::kRs16;
  wsdf::PcapSourceOptions source_options;
  source_options.rate = 0.0;  // as fast as possible
  std::string error;
  std::unique_ptr<wsdf::PcapPacketSource> source =
      wsdf::PcapPacketSource::Open(file.Set(data + 1, size - 1), source_options, &error);
  if (!source) {
    if (error.empty()) std::abort();
    return 0;
  }
  std::uint64_t points = 0;
  RoboSenseDriver driver(driver_options, [&](wsdf::LidarFrame&& frame) { points += frame.points.size(); });
  source->Run([&](wsdf::SensorTime receive_time, std::uint16_t port, std::span<const std::uint8_t> payload) {
    driver.OnPacket(port, payload, receive_time);
  });
  driver.Flush();
  if (source->stats().delivered > source->stats().records) std::abort();
  return 0;
}
