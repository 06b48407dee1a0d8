#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/sensor_time.h"

namespace wsdf::runtime::test {

/// A recording as the tests send it to a daemon on loopback: RoboSense datagrams from a pcap and CAN frame
/// images from a candump log, merged in time order. Test helper (the product's replay tool is wsdf-replay).
class LoopbackSender {
 public:
  /// Reads the pcap (and the candump log unless empty); false with `*error` on failure.
  bool Load(const std::filesystem::path& pcap, const std::filesystem::path& candump, std::string* error);

  /// Sends everything at `speed` × real time (0 = as fast as possible): MSOP/DIFOP to 127.0.0.1 at the
  /// given ports (the pcap's 6699/7788 are mapped to them), CAN images to the AF_UNIX datagram socket at
  /// `can_socket` (skipped when empty). Returns the number of datagrams sent.
  std::size_t Send(double speed, std::uint16_t msop_port, std::uint16_t difop_port,
                   const std::string& can_socket) const;

  /// Sends `count` datagrams of junk (random lengths and bytes) to 127.0.0.1:`port`.
  static void SendGarbage(std::uint16_t port, int count);

  double duration_s() const;
  std::size_t lidar_datagrams() const;

 private:
  struct Item {
    SensorTime stamp{};
    bool can = false;
    std::uint16_t port = 0;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Item> items_;
};

}  // namespace wsdf::runtime::test
