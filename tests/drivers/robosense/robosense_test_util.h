#pragma once

// Helpers shared by the RoboSense tests: fixture paths, reading captures and reference clouds.

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/sensor_time.h"
#include "drivers/robosense/pcap_packet_source.h"

namespace wsdf::robosense::test_util {

inline std::string DataPath(const std::string& name) {
  return std::string(WSDF_TEST_DATA_DIR) + "/robosense/" + name;
}

struct CapturedPacket {
  SensorTime time{};
  std::uint16_t port = 0;
  std::vector<std::uint8_t> payload;
};

/// Every UDP datagram of a capture (ports 6699 and 7788), as fast as possible.
inline std::vector<CapturedPacket> ReadCapture(const std::string& path) {
  std::vector<CapturedPacket> packets;
  std::string error;
  PcapSourceOptions options;
  options.rate = 0.0;
  auto source = PcapPacketSource::Open(path, options, &error);
  if (!source) return packets;
  source->Run([&](SensorTime time, std::uint16_t port, std::span<const std::uint8_t> payload) {
    packets.push_back({time, port, {payload.begin(), payload.end()}});
  });
  return packets;
}

/// One point of a reference PCD (fields x y z intensity return_type channel azimuth elevation
/// distance time_stamp, as written by nebula).
struct ReferencePoint {
  double x = 0, y = 0, z = 0, intensity = 0;
  int channel = 0;
};

/// The points of an ASCII PCD with the nebula field layout; empty if unreadable.
inline std::vector<ReferencePoint> ReadReferencePcd(const std::string& path) {
  std::vector<ReferencePoint> points;
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line) && line.rfind("DATA ascii", 0) != 0) {
  }
  while (std::getline(file, line)) {
    std::istringstream fields(line);
    ReferencePoint point;
    int return_type = 0;
    fields >> point.x >> point.y >> point.z >> point.intensity >> return_type >> point.channel;
    if (fields) points.push_back(point);
  }
  return points;
}

}  // namespace wsdf::robosense::test_util
