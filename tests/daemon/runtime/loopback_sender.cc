#include "tests/daemon/runtime/loopback_sender.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <random>
#include <thread>

#include "drivers/can/can_frame_bytes.h"
#include "drivers/can/candump_log_reader.h"
#include "drivers/robosense/pcap_packet_source.h"

namespace wsdf::runtime::test {
namespace {

sockaddr_in Loopback(std::uint16_t port) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return address;
}

}  // namespace

bool LoopbackSender::Load(const std::filesystem::path& pcap, const std::filesystem::path& candump,
                          std::string* error) {
  items_.clear();
  PcapSourceOptions options;
  options.rate = 0.0;
  auto source = PcapPacketSource::Open(pcap.string(), options, error);
  if (!source) return false;
  *error = source->Run([&](SensorTime t, std::uint16_t port, std::span<const std::uint8_t> payload) {
    items_.push_back({t, false, port, {payload.begin(), payload.end()}});
  });
  if (!error->empty()) return false;
  if (!candump.empty()) {
    auto reader = can::CandumpLogReader::Open(candump, error);
    if (!reader) return false;
    while (const auto record = reader->Next()) {
      items_.push_back({record->frame.stamp, true, 0, can::CanFrameToBytes(record->frame)});
    }
  }
  std::stable_sort(items_.begin(), items_.end(),
                   [](const Item& a, const Item& b) { return a.stamp < b.stamp; });
  return !items_.empty();
}

std::size_t LoopbackSender::Send(double speed, std::uint16_t msop_port, std::uint16_t difop_port,
                                 const std::string& can_socket) const {
  const int udp = socket(AF_INET, SOCK_DGRAM, 0);
  const int unix_fd = socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un can_address{};
  can_address.sun_family = AF_UNIX;
  std::strncpy(can_address.sun_path, can_socket.c_str(), sizeof(can_address.sun_path) - 1);
  const sockaddr_in msop = Loopback(msop_port), difop = Loopback(difop_port);
  const auto wall_start = std::chrono::steady_clock::now();
  std::size_t sent = 0;
  for (const Item& item : items_) {
    if (speed > 0.0) {
      const double offset_s = ToSeconds(item.stamp - items_.front().stamp) / speed;
      std::this_thread::sleep_until(wall_start +
                                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(offset_s)));
    }
    if (item.can) {
      if (can_socket.empty()) continue;
      sendto(unix_fd, item.bytes.data(), item.bytes.size(), 0,
             reinterpret_cast<const sockaddr*>(&can_address), sizeof(can_address));
    } else {
      const sockaddr_in& to = item.port == 7788 ? difop : msop;
      sendto(udp, item.bytes.data(), item.bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to),
             sizeof(to));
      // As fast as possible still paces a little, so that the loopback socket buffers do not overflow.
      if (speed == 0.0 && sent % 64 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ++sent;
  }
  close(udp);
  close(unix_fd);
  return sent;
}

void LoopbackSender::SendGarbage(std::uint16_t port, int count) {
  const int udp = socket(AF_INET, SOCK_DGRAM, 0);
  const sockaddr_in to = Loopback(port);
  std::mt19937 random(42);
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < count; ++i) {
    bytes.resize(1 + random() % 1500);
    for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(random());
    sendto(udp, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof(to));
  }
  close(udp);
}

double LoopbackSender::duration_s() const {
  return items_.empty() ? 0.0 : ToSeconds(items_.back().stamp - items_.front().stamp);
}

std::size_t LoopbackSender::lidar_datagrams() const {
  return static_cast<std::size_t>(
      std::count_if(items_.begin(), items_.end(), [](const Item& i) { return !i.can; }));
}

}  // namespace wsdf::runtime::test
