// libFuzzer target: a sequence of MSOP datagrams through the whole driver, so that frame assembly (the
// split at azimuth 0, gaps, return modes, the calibration in use) is exercised across packets, not one
// packet at a time. Byte 0 holds the flags (bit 0: Helios-16P, bit 1: dual return); the rest is cut into
// 1248-byte packets (the last one may be short), fed in order 0.5 ms apart. The seeds are runs of real
// Helios-16P packets across a frame boundary (fuzz/robosense/corpus/).
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "drivers/robosense/robosense_driver.h"
#include "drivers/robosense/robosense_model.h"

using namespace wsdf::robosense;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  RoboSenseDriverOptions options;
  options.model = (data[0] & 0x01) ? RoboSenseModel::kHelios16P : RoboSenseModel::kRs16;
  options.initial_return_mode = (data[0] & 0x02) ? ReturnMode::kDual : ReturnMode::kStrongest;
  std::uint64_t frames = 0, points = 0;
  RoboSenseDriver driver(options, [&](wsdf::LidarFrame&& frame) {
    ++frames;
    points += frame.points.size();
  });
  const std::span<const std::uint8_t> packets(data + 1, size - 1);
  wsdf::SensorTime receive_time{};
  for (std::size_t offset = 0; offset < packets.size(); offset += kPacketBytes) {
    const std::size_t length = std::min(kPacketBytes, packets.size() - offset);
    driver.OnPacket(options.msop_port, packets.subspan(offset, length), receive_time);
    receive_time += std::chrono::microseconds(500);
  }
  driver.Flush();
  const RoboSenseDriverStats stats = driver.stats();
  if (stats.frames != frames || stats.points != points) std::abort();
  return 0;
}
