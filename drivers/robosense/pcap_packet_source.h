#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/robosense/packet_callback.h"

struct pcap;

namespace wsdf {

/// Options of PcapPacketSource.
struct PcapSourceOptions {
  /// UDP destination ports to deliver (BPF filter, plain and VLAN-tagged); empty = every UDP datagram.
  std::vector<std::uint16_t> ports{6699, 7788};
  /// Replay speed relative to the capture's own timestamps: 1 = real time, N = N times faster,
  /// 0 = as fast as possible.
  double rate = 1.0;

  std::string Validate() const;
};

/// Counters of PcapPacketSource.
struct PcapSourceStats {
  std::uint64_t records = 0;             ///< Records that passed the BPF filter.
  std::uint64_t delivered = 0;           ///< Datagrams handed to the callback.
  std::uint64_t truncated_captures = 0;  ///< Records captured shorter than on the wire (snaplen).
  std::uint64_t malformed = 0;           ///< Records whose Ethernet/IPv4/UDP headers could not be parsed.
};

/// Replays UDP datagrams from a pcap/pcapng capture through libpcap (pcap_open_offline with
/// nanosecond precision, pcap_compile/pcap_setfilter, pcap_next_ex). Only Ethernet captures are
/// accepted (as rs_driver). The callback receives the record timestamp as the receive time.
/// Run() blocks on the calling thread; Stop() may be called from any thread.
class PcapPacketSource {
 public:
  /// Opens `path`. Returns nullptr and sets `*error` on failure (missing file, not a capture,
  /// unsupported link type, invalid options).
  static std::unique_ptr<PcapPacketSource> Open(const std::string& path, const PcapSourceOptions& options,
                                                std::string* error);
  ~PcapPacketSource();
  PcapPacketSource(const PcapPacketSource&) = delete;
  PcapPacketSource& operator=(const PcapPacketSource&) = delete;

  /// Delivers every matching datagram, paced by `rate`, until the end of the file or Stop().
  /// Returns an error message if reading failed part-way (a truncated file), empty otherwise.
  std::string Run(const PacketCallback& on_packet);
  void Stop() { stop_requested_ = true; }

  const PcapSourceStats& stats() const { return stats_; }

 private:
  PcapPacketSource(pcap* handle, const PcapSourceOptions& options);
  void Pace(SensorTime capture_time);

  pcap* handle_;
  PcapSourceOptions options_;
  PcapSourceStats stats_;
  std::atomic<bool> stop_requested_{false};
  bool pacing_started_ = false;
  SensorTime first_capture_time_{};
  std::chrono::steady_clock::time_point first_wall_time_{};
};

/// The BPF filter expression for `ports` (plain and VLAN-tagged UDP); "udp" when empty.
std::string PcapFilterForPorts(const std::vector<std::uint16_t>& ports);

}  // namespace wsdf
